# tests/normals
