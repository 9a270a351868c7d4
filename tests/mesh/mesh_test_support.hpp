// Comparisons of meshes for the mesh tests.
#pragma once

#include "contour/mesh.hpp"

#include <gtest/gtest.h>

namespace contour::testing {

// Bit-identical vertices (absolute), identical triangles.
inline ::testing::AssertionResult meshes_identical(const Mesh& a, const Mesh& b)
{
    if (a.vertices.size() != b.vertices.size())
        return ::testing::AssertionFailure() << a.vertices.size() << " vs " << b.vertices.size() << " vertices";
    if (a.triangles.size() != b.triangles.size())
        return ::testing::AssertionFailure() << a.triangles.size() << " vs " << b.triangles.size() << " triangles";
    for (size_t v = 0; v < a.vertices.size(); ++v)
        if (a.absolute(v) != b.absolute(v)) return ::testing::AssertionFailure() << "vertex " << v << " differs";
    for (size_t t = 0; t < a.triangles.size(); ++t)
        if (a.triangles[t] != b.triangles[t]) return ::testing::AssertionFailure() << "triangle " << t << " differs";
    return ::testing::AssertionSuccess();
}

}  // namespace contour::testing
