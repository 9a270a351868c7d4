#include "contour/mesh/mesh_file.hpp"

#include "contour/mesh/dxf.hpp"
#include "contour/mesh/obj.hpp"
#include "contour/mesh/ply.hpp"
#include "contour/mesh/stl.hpp"
#include "contour/mesh/surpac.hpp"

#include <cctype>

namespace contour {

Result<MeshFormat> mesh_format_from_path(const std::string& path)
{
    const size_t dot = path.rfind('.');
    const size_t slash = path.rfind('/');
    std::string extension = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot);
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension == ".ply") return MeshFormat::ply;
    if (extension == ".obj") return MeshFormat::obj;
    if (extension == ".stl") return MeshFormat::stl;
    if (extension == ".dxf") return MeshFormat::dxf;
    if (extension == ".dtm") return MeshFormat::surpac_dtm;
    return Status::error(Errc::invalid_argument, "unknown mesh file extension '" + extension + "' in " + path +
                                                     " (expected .ply .obj .stl .dxf .dtm)");
}

Status save_mesh(const std::string& path, const Mesh& mesh)
{
    CT_ASSIGN_OR_RETURN(const MeshFormat format, mesh_format_from_path(path));
    switch (format) {
        case MeshFormat::ply: return write_ply(path, mesh);
        case MeshFormat::obj: return write_obj(path, mesh);
        case MeshFormat::stl: return write_stl(path, mesh);
        case MeshFormat::dxf: return write_dxf(path, mesh);
        case MeshFormat::surpac_dtm: return write_surpac_dtm(path, mesh);
    }
    return Status::error(Errc::internal, "unhandled mesh format");
}

Result<Mesh> load_mesh(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const MeshFormat format, mesh_format_from_path(path));
    switch (format) {
        case MeshFormat::ply: return read_ply(path);
        case MeshFormat::obj: return read_obj(path);
        case MeshFormat::stl: return read_stl(path);
        case MeshFormat::dxf: return read_dxf(path);
        case MeshFormat::surpac_dtm: return read_surpac_dtm(path);
    }
    return Status::error(Errc::internal, "unhandled mesh format");
}

}  // namespace contour
