# tests/mesh
