#include "model/yaml_limits.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "model/model.hpp"

namespace eomgen {

namespace {

// Measures the document as the node tree a walk over it would see: every alias
// stands for the whole node it names.
class LimitChecker : public YAML::EventHandler {
public:
    LimitChecker(std::string file, const YamlLimits& limits) : file_(std::move(file)), limits_(limits) {}

    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override {
        leaf(mark, anchor);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        for (const Open& o : open_)
            if (o.anchor == anchor && anchor != YAML::NullAnchor)
                fail(mark, "a YAML alias refers to a node that contains it (a cycle)");
        const auto it = done_.find(anchor);
        if (it == done_.end()) return;  // an unknown alias: yaml-cpp reports it
        add(mark, it->second.nodes, it->second.height);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        start(mark, anchor);
    }
    void OnSequenceEnd() override { end(); }
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        start(mark, anchor);
    }
    void OnMapEnd() override { end(); }

private:
    struct Size {
        long nodes = 0;
        int height = 0;  // levels of collections below and including the node
    };
    struct Open {
        YAML::anchor_t anchor;
        Size size;
    };

    [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
        throw ModelError(SourceLocation{file_, mark.line + 1, mark.column + 1}, message);
    }

    // A node of `nodes` nodes and `height` levels at the current position.
    void add(const YAML::Mark& mark, long nodes, int height) {
        total_ += nodes;
        if (total_ > limits_.max_nodes)
            fail(mark, "the model has more than " + std::to_string(limits_.max_nodes) +
                           " YAML nodes (YAML aliases counted as the nodes they repeat)");
        if (static_cast<long>(open_.size()) + height > limits_.max_depth)
            fail(mark, "the model is nested more than " + std::to_string(limits_.max_depth) +
                           " levels deep (YAML aliases expanded)");
        if (!open_.empty()) {
            open_.back().size.nodes += nodes;
            open_.back().size.height = std::max(open_.back().size.height, height + 1);
        }
    }

    void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
        add(mark, 1, 0);
        if (anchor != YAML::NullAnchor) done_[anchor] = Size{1, 0};
    }

    void start(const YAML::Mark& mark, YAML::anchor_t anchor) {
        add(mark, 1, 1);
        // The collection itself was counted in its parent; its content is added on end.
        open_.push_back(Open{anchor, Size{1, 1}});
    }

    void end() {
        const Open o = open_.back();
        open_.pop_back();
        if (!open_.empty()) {
            open_.back().size.nodes += o.size.nodes - 1;  // the collection node was added at its start
            open_.back().size.height = std::max(open_.back().size.height, o.size.height + 1);
        }
        if (o.anchor != YAML::NullAnchor) done_[o.anchor] = o.size;
    }

    std::string file_;
    YamlLimits limits_;
    std::vector<Open> open_;
    std::map<YAML::anchor_t, Size> done_;
    long total_ = 0;
};

}  // namespace

void check_yaml_limits(const std::string& text, const std::string& file, const YamlLimits& limits) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    LimitChecker checker(file, limits);
    parser.HandleNextDocument(checker);  // the first document, as YAML::Load reads
}

}  // namespace eomgen
