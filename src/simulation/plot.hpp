// The run as a PNG figure (eomgen simulate --plot), drawn by gnuplot: joint
// positions against the reference (top) and the applied torques (bottom), over
// time, titled, with units: rad and N·m for revolute joints, m and N for prismatic
// ones; a run without torques (free motion) gets the positions panel alone. Each
// joint's position is a wide solid line in a light shade of its colour, its
// reference a dashed line in a dark shade, drawn after every position so that it
// stays visible on top where the run tracks it exactly. The pngcairo terminal when
// gnuplot has it, else png.
#pragma once

#include <string>
#include <vector>

namespace eomgen {

struct PlotSpec {
    std::string title;
    std::vector<std::string> coordinates;
    std::vector<bool> prismatic;  // per coordinate
    bool reference = true;        // draw the reference positions
    bool torques = true;          // draw the torques panel
    std::string csv;              // run_table_csv's text
};

/// The PNG file's bytes. Throws std::runtime_error when gnuplot is missing or fails.
std::string render_plot(const PlotSpec& spec);

/// The gnuplot script render_plot runs: `terminal` pngcairo or png, the CSV at
/// `data`, the image written to `png`.
std::string plot_script(const PlotSpec& spec, const std::string& terminal, const std::string& data,
                        const std::string& png);

}  // namespace eomgen
