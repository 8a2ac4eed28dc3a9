// Which revolute joints turn about parallel axes: in a planar chain all of them,
// in a spatial arm such as PUMA's the shoulder and the elbow. Angles of joints
// with parallel axes add (θ2 + θ3 is the angle of link 3 about that axis), so
// sums of them are what a textbook writes (C23); sums of angles about axes that
// are not parallel have no such meaning and are written as products (C1 C2).
#pragma once

#include <vector>

#include "model/model.hpp"

namespace eomgen {

struct ParallelAxes {
    /// Per coordinate: the coordinate of the nearest revolute ancestor joint when
    /// the two axes are parallel for every value of the parameters, otherwise -1
    /// (and -1 for a prismatic coordinate).
    std::vector<int> parallel_parent;
    std::vector<bool> revolute;  // per coordinate
    /// Groups of revolute coordinates joined by parallel_parent.
    int groups() const;
};

ParallelAxes parallel_axes(const Model& model);

}  // namespace eomgen
