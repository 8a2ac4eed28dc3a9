// `eomgen derive --pdf`: the LaTeX document compiled by pdflatex (Debian's texlive)
// in a private temporary directory. The PDF's bytes are returned so that the caller
// writes it through write_outputs (all or nothing); a TeX error throws and writes
// nothing.
#pragma once

#include <stdexcept>
#include <string>

#include "model/model.hpp"

namespace eomgen {

/// pdflatex failed (missing, a TeX error, no PDF): the message quotes the log.
class PdfError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Compiles `latex` (a complete document) and returns the PDF file's content.
/// `log`, when not null, receives pdflatex's log of the last run. pdflatex runs
/// without a shell in a private temporary directory (removed on every path out) and
/// is stopped after `timeout_seconds` (a PdfError).
std::string render_pdf(const std::string& latex, std::string* log = nullptr, int timeout_seconds = 120);

/// render_pdf of `model`'s document `latex`. pdflatex typesets Latin text but not
/// every Unicode character: a title or doc string with one it cannot typeset is a
/// ModelError at that text (other failures stay PdfErrors).
std::string model_pdf(const Model& model, const std::string& latex);

}  // namespace eomgen
