// Where a byte offset of an input text is, as the messages say it: line and column,
// both from 1, the column counted in bytes from the start of the line (as YAML's
// marks count them, so that every FILE:LINE:COL of a file agrees).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen {

/// The starts of a text's lines, for many lookups (a binary search each).
class LineIndex {
public:
    explicit LineIndex(const std::string& text);
    /// {file, 0, 0} for npos; an offset past the end is at the end.
    SourceLocation location(const std::string& file, std::size_t offset) const;

private:
    std::vector<std::size_t> line_starts_;
    std::size_t size_;
};

/// One lookup: LineIndex(text).location(file, offset) without keeping the index.
SourceLocation location_in_text(const std::string& file, const std::string& text, std::size_t offset);

}  // namespace eomgen
