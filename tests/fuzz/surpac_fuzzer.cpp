// The Surpac reader: the input is the .str text, a NUL byte, then the .dtm
// text (no NUL: all of it is the .str and the .dtm is empty).
#include "contour/mesh/surpac.hpp"
#include "mesh_fuzz.hpp"

namespace {

contour::Result<std::string> encode_both(const contour::Mesh& mesh) {
    auto files = contour::encode_surpac(mesh, "encoded.str");
    if (!files.ok()) return files.status();
    return files->str + std::string(1, '\0') + files->dtm;
}

contour::Result<contour::Mesh> decode_both(std::string_view bytes, const std::string& name) {
    const size_t split = bytes.find('\0');
    const std::string_view str = bytes.substr(0, split);
    const std::string_view dtm = split == std::string_view::npos ? std::string_view() : bytes.substr(split + 1);
    return contour::decode_surpac(str, name + ".str", dtm, name + ".dtm");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    auto mesh = decode_both(contour::fuzz::as_text(data, size), "fuzz");
    if (!mesh.ok()) return 0;
    contour::fuzz::check_decoded_mesh(*mesh);
    contour::fuzz::check_round_trip(*mesh, encode_both, decode_both);
    return 0;
}
