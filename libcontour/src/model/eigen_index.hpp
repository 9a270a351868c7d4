// Eigen indexes with a signed type; the model's sizes are size_t. One conversion, named.
#pragma once

#include <Eigen/Core>

#include <cstddef>

namespace contour::model_detail {

inline Eigen::Index idx(size_t i)
{
    return static_cast<Eigen::Index>(i);
}

}  // namespace contour::model_detail
