#include "script.hpp"

#include <charconv>
#include <sstream>

namespace contour::tablet {

const std::vector<ScriptCommandSpec>& script_commands()
{
    static const std::vector<ScriptCommandSpec> commands = {
        {"camera", 1, "camera SPEC: /dev/videoN, libcamera:ID or sim:DIR"},
        {"screen", 1, "screen NAME: Capture, Crop, Vectorize, Georeference, Normals, Model, Export"},
        {"screenshot", 0, "screenshot: writes NN_<screen>.png into the screenshot directory"},
        {"snap", 0, "snap: saves the camera's next frame as a new sketch"},
        {"crop", 8, "crop x1 y1 ... x4 y4: the drawing's corners, TL TR BR BL"},
        {"vectorize", 0, "vectorize: lines from the cropped photo"},
        {"tap_line", 3, "tap_line X Y ACTION: ACTION is delete, contact, drift_outline or split"},
        {"join", 4, "join X1 Y1 X2 Y2: joins the lines nearest the two points"},
        {"station", 4, "station NAME E N RL"},
        {"georef", 7, "georef STATION KIND AZIMUTH PLUNGE FACE_DISTANCE WIDTH HEIGHT"},
        {"control_point", 5, "control_point PX PY E N RL"},
        {"apply_georef", 0, "apply_georef: fits and saves the sketch's placement"},
        {"update", 0, "update: rebuilds the model on the worker thread and waits for it"},
        {"update_timed", 1, "update_timed FILE: update, writing the frame times drawn meanwhile to FILE (JSON)"},
        {"update_cancel", 0, "update_cancel: starts an update and cancels it at its first progress report"},
        {"pin_suggested", 0, "pin_suggested: pins the best suggested segment as estimated"},
        {"pin_segment", 2, "pin_segment POLYLINE SEGMENT: pins the segment's normal as estimated"},
        {"flip_segment", 2, "flip_segment POLYLINE SEGMENT: pins the opposite of the estimate"},
        {"orbit", 3, "orbit YAW PITCH ZOOM: the 3D view's angles (degrees) and zoom"},
        {"restore_model", 1, "restore_model VERSION: shows an earlier model version"},
        {"export", 1, "export FILE: saves the current mesh (.ply .obj .stl .dxf .dtm)"},
        {"select_sketch", 1, "select_sketch ID"},
        {"normals", 1, "normals FILE: writes the model's vertex normals (N.csv: polyline_id,vertex,x,y,z,nx,ny,nz)"},
        {"tap", 2, "tap X Y: a finger taps the window at X, Y (pixels)"},
        {"tap_button", 1, "tap_button LABEL: taps the button labelled LABEL (underscores for spaces)"},
        {"tap_segment", 2, "tap_segment POLYLINE SEGMENT: taps the segment where the 3D view draws it"},
        {"tap_suggested", 0, "tap_suggested: taps the best suggested pin's segment in the 3D view"},
    };
    return commands;
}

Result<std::vector<ScriptCommand>> parse_script(const std::string& text, const std::string& file_name)
{
    std::vector<ScriptCommand> out;
    std::istringstream lines(text);
    std::string raw;
    int number = 0;
    while (std::getline(lines, raw)) {
        ++number;
        const size_t hash = raw.find('#');
        std::istringstream words(raw.substr(0, hash));
        ScriptCommand command;
        command.line = number;
        if (!(words >> command.name)) continue;
        for (std::string word; words >> word;) {
            command.words.push_back(word);
            double value = 0;
            const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
            if (error == std::errc() && end == word.data() + word.size()) command.numbers.push_back(value);
        }
        const ScriptCommandSpec* spec = nullptr;
        for (const ScriptCommandSpec& candidate : script_commands())
            if (command.name == candidate.name) spec = &candidate;
        const std::string where = file_name + ":" + std::to_string(number) + ": ";
        if (spec == nullptr) return Status::error(Errc::parse, where + "unknown command '" + command.name + "'");
        if (spec->arguments >= 0 && static_cast<int>(command.words.size()) != spec->arguments)
            return Status::error(Errc::parse, where + "expected " + std::string(spec->help));
        out.push_back(std::move(command));
    }
    return out;
}

}  // namespace contour::tablet
