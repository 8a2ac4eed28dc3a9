// Measured joint data for identification (eomgen identify): the CSV table that
// `eomgen simulate --out` writes (simulation/run_table.hpp), or any CSV with the
// same column names. Per coordinate NAME of the model the columns NAME, NAME_dot,
// NAME_ddot and tau_NAME are read by name (any order; other columns are ignored).
// Without the NAME_ddot columns the accelerations are estimated from the
// velocities by central differences over the column t,
//   qdd_k = (qd_{k+1} − qd_{k−1}) / (t_{k+1} − t_{k−1}),
// and the first and last rows are dropped (Measurements::qdd_estimated).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace eomgen {

struct Measurements {
    Eigen::MatrixXd q, qd, qdd, tau;  // samples × dof, column i = coordinate i
    bool qdd_estimated = false;       // qdd from central differences of qd (no NAME_ddot columns)
    int rows_read = 0;                // data rows in the file (before dropping the ends)
    std::vector<int> lines;           // the file's line of each sample
    std::string file;                 // the file they were read from
    int samples() const { return static_cast<int>(q.rows()); }
};

/// Parses `text` (`file` names it in messages). Malformed input, missing columns
/// (all named) and non-finite numbers throw ModelError at FILE:LINE:COL.
Measurements parse_measurements(const std::string& text, const std::string& file,
                                const std::vector<std::string>& coordinates);

}  // namespace eomgen
