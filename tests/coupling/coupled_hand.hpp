// The coupling of tests/coupling/coupled_hand.yaml, by hand (joint_coupling_test.cpp,
// joint_coupling_header_check.cpp): full coordinates j1 j2 j3 wrist left right ta tb,
// independent ones j1 j2 wrist left, q_all = S q + c.
#pragma once

#include <Eigen/Core>

namespace eomgen::test {

struct CoupledHand {
    Eigen::Matrix<double, 8, 4> S = Eigen::Matrix<double, 8, 4>::Zero();
    Eigen::Matrix<double, 8, 1> c = Eigen::Matrix<double, 8, 1>::Zero();
    CoupledHand() {
        S(0, 0) = 1;                  // j1
        S(1, 1) = 1;                  // j2
        S(2, 1) = -1, c(2) = 0.3127;  // j3 = -j2 + 0.3127
        S(3, 2) = 1;                  // wrist
        S(4, 3) = 1;                  // left
        S(5, 3) = 1, c(5) = 0.0021;   // right = left + 0.0021
        S(6, 2) = 2;                  // ta = 2 wrist
        S(7, 2) = -1, c(7) = 0.1;     // tb = -ta/2 + 0.1 = -wrist + 0.1
    }
};

}  // namespace eomgen::test
