// contour_tablet: the field-tablet app.
//   contour_tablet --project P.db [--camera DIR] [--size WxH] [--scale S]
//                  [--update-threads N] [--update-nice N]
//                  [--script FILE --screenshot-dir DIR]
// With --script the app runs the commands of FILE (tablet_app/src/script.cpp)
// in its window, writes a PNG of each "screenshot", and exits 0, or 1 with
// the failing line on standard error.
#include "screens.hpp"
#include "contour/freed_memory.hpp"
#include "screenshot.hpp"
#include "script_runner.hpp"
#include "theme.hpp"
#include "touch_input.hpp"

#include "contour/atomic_file.hpp"

#include <GL/gl.h>
#include <SDL.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <array>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace {

using namespace contour::tablet;

struct Options {
    std::string project, camera, script, screenshot_dir;
    int width = 1280, height = 800;
    float scale = 0;
    UpdateSettings update;
};

int usage()
{
    std::fputs("usage: contour_tablet --project P.db [--camera DIR] [--size WxH] [--scale S]\n"
               "                      [--update-threads N] [--update-nice N]\n"
               "                      [--script FILE --screenshot-dir DIR]\n"
               "  --update-threads N  threads of a model update (default: every hardware thread)\n"
               "  --update-nice N     the update runs N nice levels below the UI, 0..19 (default 10)\n",
               stderr);
    return 2;
}

bool parse_int(const std::string& text, int low, int high, int& value)
{
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    return r.ec == std::errc() && r.ptr == text.data() + text.size() && value >= low && value <= high;
}

bool parse_size(const std::string& text, int& width, int& height)
{
    const size_t x = text.find('x');
    if (x == std::string::npos) return false;
    const auto a = std::from_chars(text.data(), text.data() + x, width);
    const auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), height);
    return a.ec == std::errc() && b.ec == std::errc() && width >= 640 && height >= 400;
}

class App : public ScriptHooks {
public:
    App(SDL_Window* window, Ui& ui) : window_(window), ui_(ui) {}

    // One frame: events, the UI, the swap. Returns false when the window was closed.
    bool run_frame(const std::string& screenshot_path = "")
    {
        int w = 0, h = 0;
        SDL_GetWindowSize(window_, &w, &h);
        for (SDL_Event event; SDL_PollEvent(&event);) {
            if (event.type == SDL_QUIT) return false;
            // A camera frame needs one frame drawn, not the settling that input needs.
            if (event.type != frame_ready_event) frames_since_event_ = 0;
            if (!touch_.handle(event, w, h)) ImGui_ImplSDL2_ProcessEvent(&event);
        }
        ++frames_since_event_;
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplSDL2_NewFrame();
        ui_.mesh.begin_frame();
        // Off the Capture screen previews are dropped unconverted, and so wake nobody.
        if (CameraFeed* camera = ui_.session.camera()) camera->set_previews_wanted(ui_.session.screen() == "Capture");
        touch_.apply_to_imgui();
        ui_.gesture = touch_.take_gesture();
        ImGui::NewFrame();
        draw_ui(ui_);
        ImGui::Render();
        int fw = 0, fh = 0;
        SDL_GL_GetDrawableSize(window_, &fw, &fh);
        glViewport(0, 0, fw, fh);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!screenshot_path.empty()) screenshot_status_ = write_screenshot(screenshot_path, fw, fh);
        SDL_GL_SwapWindow(window_);
        return true;
    }

    void frame() override { run_frame(); }

    // Interactive mode between frames: at the display's rate while something moves,
    // else asleep until an event (a tap, a camera frame) or what is due: an idle
    // tablet draws nothing, and during an update the worker gets the cores back.
    void wait_if_idle()
    {
        // ImGui settles hover and active states over a few frames after an event.
        constexpr int kSettleFrames = 4;
        if (frames_since_event_ < kSettleFrames || !touch_.idle()) return;
        Session& session = ui_.session;
        if (session.worker().state() == ModelWorker::State::running || !session.georef_draft_saved())
            SDL_WaitEventTimeout(nullptr, 100);  // the progress bar moves; the typed form's save falls due
        else if (ImGui::GetIO().WantTextInput)
            SDL_WaitEventTimeout(nullptr, 250);  // the text cursor blinks
        else
            SDL_WaitEvent(nullptr);
    }

    contour::Status screenshot(const std::string& screen) override
    {
        // A few frames first: layout settles and fonts are uploaded.
        for (int i = 0; i < 3; ++i) run_frame();
        char name[64];
        std::snprintf(name, sizeof name, "%02d_%s.png", ++screenshots_, screen.c_str());
        run_frame((std::filesystem::path(screenshot_dir) / name).string());
        return screenshot_status_;
    }

    void orbit(double yaw_deg, double pitch_deg, double zoom) override
    {
        ui_.view.yaw_deg = yaw_deg;
        ui_.view.pitch_deg = pitch_deg;
        ui_.view.zoom = zoom;
    }

    // As a touch screen's driver does: a finger down, frames, the finger up, frames; TouchInput
    // takes the events from SDL's queue as it takes a real finger's.
    contour::Status tap(double x, double y) override
    {
        int w = 0, h = 0;
        SDL_GetWindowSize(window_, &w, &h);
        if (!(x >= 0 && y >= 0 && x < w && y < h))
            return contour::Status::error(contour::Errc::invalid_argument, "the tap is outside the window");
        SDL_Event event{};
        event.tfinger.touchId = 1;
        event.tfinger.fingerId = 1;
        event.tfinger.x = static_cast<float>(x / w);
        event.tfinger.y = static_cast<float>(y / h);
        event.tfinger.pressure = 1.0f;
        // The pointer pacer moves, presses and releases on frames of their own; ImGui settles after.
        for (const Uint32 type : {static_cast<Uint32>(SDL_FINGERDOWN), static_cast<Uint32>(SDL_FINGERUP)}) {
            event.type = type;
            event.tfinger.timestamp = SDL_GetTicks();
            if (SDL_PushEvent(&event) < 0)
                return contour::Status::error(contour::Errc::internal, std::string("SDL_PushEvent: ") + SDL_GetError());
            for (int i = 0; i < 4; ++i) run_frame();
        }
        return contour::Status::success();
    }

    contour::Result<std::array<double, 2>> button_position(const std::string& label) override
    {
        run_frame();  // the layout of the screen as it is now
        const std::optional<ImVec2> at = button_centre(label);
        if (!at) return contour::Status::error(contour::Errc::not_found, "no button '" + label + "' on " + ui_.session.screen());
        return std::array<double, 2>{at->x, at->y};
    }

    contour::Result<std::array<double, 2>> segment_position(int64_t polyline_id, int32_t segment) override
    {
        run_frame();
        const std::optional<ImVec2> at = segment_centre(ui_, polyline_id, segment);
        if (!at)
            return contour::Status::error(contour::Errc::not_found, "segment " + std::to_string(segment) + " of polyline " +
                                                                        std::to_string(polyline_id) + " is not in a 3D view");
        return std::array<double, 2>{at->x, at->y};
    }

    std::string screenshot_dir;
    Uint32 frame_ready_event = 0;  // the SDL event type of a converted camera frame

private:
    SDL_Window* window_;
    Ui& ui_;
    TouchInput touch_;
    int frames_since_event_ = 0;
    int screenshots_ = 0;
    contour::Status screenshot_status_;
};

int run(const Options& options)
{
    auto session = Session::open(options.project);
    if (!session.ok()) {
        // A damaged or foreign file gets its message, never a crash.
        const std::string message = session.status().message();
        std::fprintf(stderr, "contour_tablet: %s\n", message.c_str());
        if (options.script.empty())
            SDL_ShowSimpleMessageBox(SDL_MESSAGEBOX_ERROR, "Cannot open the project", message.c_str(), nullptr);
        return 1;
    }
    (*session)->worker().set_settings(options.update);

    // Touch: no synthesised mouse events (TouchInput handles fingers), no auto-capture.
    SDL_SetHint(SDL_HINT_TOUCH_MOUSE_EVENTS, "0");
    SDL_SetHint(SDL_HINT_MOUSE_AUTO_CAPTURE, "0");
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0) {
        std::fprintf(stderr, "contour_tablet: SDL: %s\n", SDL_GetError());
        return 1;
    }
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);  // the mesh (mesh_renderer.cpp)
    SDL_Window* window = SDL_CreateWindow("contour tablet", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, options.width,
                                          options.height, SDL_WINDOW_OPENGL | SDL_WINDOW_ALLOW_HIGHDPI);
    SDL_GLContext context = window != nullptr ? SDL_GL_CreateContext(window) : nullptr;
    if (context == nullptr) {
        std::fprintf(stderr, "contour_tablet: OpenGL 3.3: %s\n", SDL_GetError());
        if (window != nullptr) SDL_DestroyWindow(window);
        SDL_Quit();
        return 1;
    }
    SDL_GL_MakeCurrent(window, context);
    // A converted camera frame wakes the event loop (SDL_PushEvent may be called from any thread).
    const Uint32 frame_ready = SDL_RegisterEvents(1);
    if (frame_ready != static_cast<Uint32>(-1))  // else the preview moves on the next touch only
        (*session)->set_frame_listener([frame_ready] {
            SDL_Event event{};
            event.type = frame_ready;
            SDL_PushEvent(&event);
        });
    if (!options.camera.empty()) {
        const contour::Status status = (*session)->set_camera(options.camera);
        if (!status.ok()) (*session)->message = status.to_string();
    }
    SDL_GL_SetSwapInterval(options.script.empty() ? 1 : 0);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    apply_theme(display_scale(SDL_GetWindowDisplayIndex(window), options.scale));
    ImGui_ImplSDL2_InitForOpenGL(window, context);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    int exit_code = 0;
    {
        TextureCache textures;
        MeshRenderer mesh;
        Ui ui(**session, textures, mesh);
        App app(window, ui);
        app.screenshot_dir = options.screenshot_dir;
        app.frame_ready_event = frame_ready;
        if (!options.script.empty()) {
            ui.poll_in_draw = false;
            auto text = contour::read_file(options.script);
            auto commands = text.ok() ? parse_script(*text, options.script)
                                      : contour::Result<std::vector<ScriptCommand>>(text.status());
            if (!commands.ok()) {
                std::fprintf(stderr, "contour_tablet: %s\n", commands.status().to_string().c_str());
                exit_code = 1;
            } else {
                for (const ScriptCommand& command : *commands) {
                    const contour::Status status = run_script_command(**session, command, app);
                    if (!status.ok()) {
                        std::fprintf(stderr, "contour_tablet: %s\n", status.to_string().c_str());
                        exit_code = 1;
                        break;
                    }
                    app.frame();
                }
            }
        } else {
            while (app.run_frame()) app.wait_if_idle();
        }
        (*session)->worker().cancel();
        (*session)->worker().wait();
        (*session)->close_camera();  // its converter thread wakes SDL's loop: it goes before SDL does
        // The last keystrokes of the Georeference form, before the window goes.
        if (const contour::Status saved = (*session)->save_georef_draft(); !saved.ok()) {
            std::fprintf(stderr, "contour_tablet: %s\n", saved.to_string().c_str());
            exit_code = 1;
        }
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    SDL_GL_DeleteContext(context);
    SDL_DestroyWindow(window);
    SDL_Quit();
    return exit_code;
}

}  // namespace

int main(int argc, char** argv)
{
    contour::keep_freed_memory();  // reuse what each stage frees (contour/freed_memory.hpp)
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            usage();
            return 0;
        }
        if (i + 1 >= argc) return usage();
        const std::string value = argv[++i];
        if (arg == "--project") options.project = value;
        else if (arg == "--camera") options.camera = value;
        else if (arg == "--script") options.script = value;
        else if (arg == "--screenshot-dir") options.screenshot_dir = value;
        else if (arg == "--size") {
            if (!parse_size(value, options.width, options.height)) return usage();
        } else if (arg == "--update-threads") {
            if (!parse_int(value, 1, 256, options.update.threads)) return usage();
        } else if (arg == "--update-nice") {
            if (!parse_int(value, 0, 19, options.update.nice)) return usage();
        } else if (arg == "--scale") {
            const auto r = std::from_chars(value.data(), value.data() + value.size(), options.scale);
            if (r.ec != std::errc() || !(options.scale >= 0.5f && options.scale <= 4.0f)) return usage();
        } else {
            return usage();
        }
    }
    if (options.project.empty() || options.script.empty() != options.screenshot_dir.empty()) return usage();
    if (!options.screenshot_dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(options.screenshot_dir, ec);
    }
    return run(options);
}
