#include "simulation/plot.hpp"

#include "emitters/code_text.hpp"
#include "system/cleanup_on_signal.hpp"
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "system/subprocess.hpp"

namespace eomgen {

namespace {

// A gnuplot single-quoted string, on one line: a line break in a title (or a path)
// would end the command, and gnuplot runs what follows it (`!`, system()).
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : escape_unprintable(s, c_style_escape)) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
}

// "rad", "m" or "rad, m" for the axis label; per curve the joint's own unit.
std::string unit_label(const std::vector<bool>& prismatic, const char* revolute, const char* linear) {
    bool r = false, p = false;
    for (bool b : prismatic) (b ? p : r) = true;
    if (r && p) return std::string(revolute) + " | " + linear;
    return p ? linear : revolute;
}

// Per joint a light shade (the position) and a dark shade (the reference) of one
// hue, cycling through six.
const char* const kLight[] = {"#7fb2e5", "#f4a582", "#8fd18f", "#c2a5cf", "#f7c873", "#80cdc1"};
const char* const kDark[] = {"#08306b", "#7f2704", "#00441b", "#3f007d", "#7a4a00", "#003c30"};

std::string colour(const char* const (&shades)[6], size_t i) { return std::string("rgb '") + shades[i % 6] + "'"; }

}  // namespace

std::string plot_script(const PlotSpec& s, const std::string& terminal, const std::string& data, const std::string& png) {
    const size_t n = s.coordinates.size();
    const bool cairo = terminal == "pngcairo";
    const char* torque_unit = cairo ? "N·m" : "N m";
    std::ostringstream g;
    g << "set terminal " << terminal << " noenhanced size 1100," << (s.torques ? 850 : 500)
      << (cairo ? " font 'Sans,10'" : "") << "\n"
      << "set output " << quoted(png) << "\n"
      << "set datafile separator ','\n"
      << "set grid\n"
      << "set key outside right top\n"
      << "set multiplot layout " << (s.torques ? 2 : 1) << ",1 title " << quoted(s.title) << "\n"
      << "set title 'Joint positions" << (s.reference ? " (solid) and reference (dashed)" : "") << "'\n"
      << "set xlabel 't [s]'\n"
      << "set ylabel " << quoted("q [" + unit_label(s.prismatic, "rad", "m") + "]") << "\n"
      << "plot ";
    // Columns (1-based): t, q (2..n+1), qd, qdd, tau (3n+2..4n+1), q_ref (4n+2..5n+1).
    // Every position first, then every reference: later curves are drawn on top.
    for (size_t i = 0; i < n; ++i) {
        const std::string unit = s.prismatic[i] ? "m" : "rad";
        g << (i ? ", " : "") << quoted(data) << " skip 1 using 1:" << 2 + i << " with lines dt 1 lw 3 lc "
          << colour(kLight, i) << " title " << quoted(s.coordinates[i] + " [" + unit + "]");
    }
    if (s.reference)
        for (size_t i = 0; i < n; ++i)
            g << ", " << quoted(data) << " skip 1 using 1:" << 4 * n + 2 + i << " with lines dt 2 lw 1.5 lc "
              << colour(kDark, i) << " title " << quoted(s.coordinates[i] + " reference");
    g << "\n";
    if (s.torques) {
        g << "set title 'Joint torques'\n"
          << "set ylabel " << quoted(std::string("tau [") + unit_label(s.prismatic, torque_unit, "N") + "]") << "\n"
          << "plot ";
        for (size_t i = 0; i < n; ++i)
            g << (i ? ", " : "") << quoted(data) << " skip 1 using 1:" << 3 * n + 2 + i << " with lines dt 1 lw 2 lc "
              << colour(kDark, i) << " title "
              << quoted("tau_" + s.coordinates[i] + " [" + (s.prismatic[i] ? "N" : torque_unit) + "]");
        g << "\n";
    }
    g << "unset multiplot\nunset output\n";
    return g.str();
}

std::string render_plot(const PlotSpec& spec) {
    const std::string dir = make_private_temp_dir("eomgen-plot");
    const RemoveOnSignal remove_on_signal(dir);
    const std::string data = dir + "/run.csv", gp = dir + "/plot.gp", png = dir + "/plot.png", log = dir + "/gnuplot.log";
    const std::vector<std::string> files = {"run.csv", "plot.gp", "plot.png", "gnuplot.log"};
    {
        std::ofstream f(data, std::ios::binary);
        f << spec.csv;
    }
    std::string failure;
    for (const std::string terminal : {"pngcairo", "png"}) {
        {
            std::ofstream f(gp, std::ios::binary | std::ios::trunc);
            f << plot_script(spec, terminal, data, png);
        }
        std::remove(png.c_str());
        const int status = run_program({"gnuplot", gp}, log);
        if (status == -1) {
            remove_dir_files(dir, files);
            throw std::runtime_error("--plot needs gnuplot, which was not found (scripts/install-deps.sh installs it)");
        }
        const std::string bytes = read_file_text(png);
        if (status == 0 && bytes.size() > 8 && bytes.compare(1, 3, "PNG") == 0) {
            remove_dir_files(dir, files);
            return bytes;
        }
        failure = read_file_text(log, 2000);
    }
    remove_dir_files(dir, files);
    throw std::runtime_error("gnuplot could not draw the plot: " + failure);
}

}  // namespace eomgen
