// The run as a PNG figure (eomgen simulate --plot), drawn by gnuplot: joint
// positions against the reference (top) and the applied torques (bottom), over
// time, titled, with units: rad and N·m for revolute joints, m and N for prismatic
// ones. The pngcairo terminal when gnuplot has it, else png.
#pragma once

#include <string>
#include <vector>

namespace eomgen {

struct PlotSpec {
    std::string title;
    std::vector<std::string> coordinates;
    std::vector<bool> prismatic;  // per coordinate
    bool reference = true;        // draw the reference positions
    std::string csv;              // run_table_csv's text
};

/// The PNG file's bytes. Throws std::runtime_error when gnuplot is missing or fails.
std::string render_plot(const PlotSpec& spec);

}  // namespace eomgen
