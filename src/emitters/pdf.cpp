#include "emitters/pdf.hpp"

#include "system/cleanup_on_signal.hpp"
#include <memory>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "system/subprocess.hpp"

namespace eomgen {

namespace {

std::string read_file(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// The TeX error lines of a log ("! ..." and the two lines after it), or its tail.
std::string error_excerpt(const std::string& log) {
    std::istringstream in(log);
    std::string line, out;
    int after = -1;
    while (std::getline(in, line)) {
        if (!line.empty() && line[0] == '!') after = 0;
        if (after >= 0 && after < 4) {
            out += "  " + line + "\n";
            ++after;
        }
    }
    if (out.empty()) out = log.size() > 600 ? log.substr(log.size() - 600) : log;
    return out;
}

// Removes the temporary directory on every path out.
struct TempDir {
    std::filesystem::path path;
    std::unique_ptr<RemoveOnSignal> remove_on_signal;  // and when a signal stops eomgen
    TempDir() {
        std::string tmpl = (std::filesystem::temp_directory_path() / "eomgen-pdf-XXXXXX").string();
        if (!::mkdtemp(tmpl.data())) throw PdfError("cannot create a temporary directory for pdflatex");
        path = tmpl;
        remove_on_signal = std::make_unique<RemoveOnSignal>(tmpl);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

}  // namespace

std::string render_pdf(const std::string& latex, std::string* log_out, int timeout_seconds) {
    TempDir dir;
    {
        std::ofstream f(dir.path / "eomgen.tex", std::ios::binary);
        f << latex;
        if (!f) throw PdfError("cannot write the LaTeX source for pdflatex");
    }
    std::string log;
    // A second run settles longtable's column widths when the first asks for it.
    for (int run = 0; run < 2; ++run) {
        // No shell: the directory's name ($TMPDIR) is never parsed as a command.
        RunOptions options;
        options.working_dir = dir.path.string();
        options.timeout_seconds = timeout_seconds;
        // Same document, same bytes: the PDF's dates and its /ID from a fixed time, not the clock.
        options.environment = {"SOURCE_DATE_EPOCH=0", "FORCE_SOURCE_DATE=1"};
        const int status = run_program({"pdflatex", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape",
                                        "eomgen.tex"},
                                       "/dev/null", options);
        if (status == kTimedOut)
            throw PdfError("pdflatex did not finish within " + std::to_string(timeout_seconds) +
                           " s and was stopped (a TeX loop?)");
        log = read_file(dir.path / "eomgen.log");
        if (status != 0 || !std::filesystem::exists(dir.path / "eomgen.pdf")) {
            if (log.empty() || status == -1)
                throw PdfError("pdflatex failed to run (is texlive installed? scripts/install-deps.sh installs it)");
            throw PdfError("pdflatex reported an error:\n" + error_excerpt(log));
        }
        if (log.find("Rerun") == std::string::npos) break;
    }
    if (log_out) *log_out = log;
    return read_file(dir.path / "eomgen.pdf");
}

std::string model_pdf(const Model& model, const std::string& latex) {
    try {
        return render_pdf(latex);
    } catch (const PdfError& e) {
        const std::string what = e.what(), key = "Unicode character ";
        const size_t at = what.find(key), end = what.find(" (U+", at);
        if (at == std::string::npos || end == std::string::npos) throw;
        const std::string character = what.substr(at + key.size(), end - at - key.size());
        const std::string code = what.substr(end + 2, what.find(')', end) - end - 2);
        const std::string why = " has the character " + character + " (" + code +
                                "), which pdflatex cannot typeset (--pdf); --latex writes the document for "
                                "another TeX engine";
        if (model.title.find(character) != std::string::npos) throw ModelError(model.title_where, "the title" + why);
        for (const auto& p : model.parameters)
            if (p.doc.find(character) != std::string::npos)
                throw ModelError(p.doc_where, "the doc of parameter '" + p.name + "'" + why);
        throw;
    }
}

}  // namespace eomgen
