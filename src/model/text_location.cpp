#include "model/text_location.hpp"

#include <algorithm>

namespace eomgen {

LineIndex::LineIndex(const std::string& text) : size_(text.size()) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') line_starts_.push_back(i + 1);
}

SourceLocation LineIndex::location(const std::string& file, std::size_t offset) const {
    if (offset == std::string::npos) return SourceLocation{file, 0, 0};
    offset = std::min(offset, size_);
    const auto line = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) - line_starts_.begin();
    return SourceLocation{file, static_cast<int>(line),
                          static_cast<int>(offset - line_starts_[static_cast<std::size_t>(line - 1)] + 1)};
}

SourceLocation location_in_text(const std::string& file, const std::string& text, std::size_t offset) {
    if (offset == std::string::npos) return SourceLocation{file, 0, 0};
    int line = 1, column = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        column = text[i] == '\n' ? 1 : column + 1;
        if (text[i] == '\n') ++line;
    }
    return SourceLocation{file, line, column};
}

}  // namespace eomgen
