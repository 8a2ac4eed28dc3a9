// The per-joint table of eomgen simulate's summary, as aligned plain text: the
// first column (the joint names) left-aligned, every other column a number and its
// unit, the numbers right-aligned so that their last digits line up, the units
// after them left-aligned, and each header right-aligned over its column. A cell
// without a unit (e.g. "passive") is right-aligned over the whole column. Widths
// count characters, not bytes ("N·m" is three wide), columns are two spaces apart,
// lines carry no trailing blanks.
#pragma once

#include <string>
#include <vector>

namespace eomgen {

struct SummaryCell {
    std::string text;  // the number (or a word, then without a unit)
    std::string unit;  // "" for none
};

/// `headers[0]` heads the names, `headers[k]` the k-th value of each row; every
/// row holds its name and headers.size() − 1 cells (std::invalid_argument otherwise).
std::string summary_table(const std::vector<std::string>& headers, const std::vector<std::string>& names,
                          const std::vector<std::vector<SummaryCell>>& rows);

/// The display width of UTF-8 text: its code points (the summary's characters are
/// all one column wide).
size_t display_width(const std::string& utf8);

}  // namespace eomgen
