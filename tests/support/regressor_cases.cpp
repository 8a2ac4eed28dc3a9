#include "support/regressor_cases.hpp"

#include <algorithm>
#include <filesystem>

#include "support/random_chain.hpp"
#include "support/test_paths.hpp"

namespace eomgen::test {

std::vector<RegressorCase> regressor_cases() {
    std::vector<RegressorCase> cases;
    std::vector<std::string> paths;
    for (const auto& e : std::filesystem::directory_iterator(source_dir() + "/models"))
        if (e.path().extension() == ".yaml" && e.path().stem().extension() != ".expected")
            paths.push_back(e.path().string());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) cases.push_back({p, load_model(p)});
    for (unsigned seed = 1; seed <= 8; ++seed)
        cases.push_back({"random chain " + std::to_string(seed),
                         parse_model(random_chain_yaml(seed, 2 + static_cast<int>(seed % 5)), "<random chain>")});
    for (unsigned seed = 1; seed <= 4; ++seed)
        cases.push_back({"random tree " + std::to_string(seed),
                         parse_model(random_tree_yaml(seed, 3 + static_cast<int>(seed % 3)), "<random tree>")});
    cases.push_back({"cad chain 6", parse_model(random_cad_chain_yaml(1, 6), "<cad>")});
    cases.push_back({"cad chain 7 symbolic", parse_model(random_cad_chain_yaml(3, 7, CadInertia::Symbolic), "<cad>")});
    return cases;
}

std::vector<GiNaC::ex> flatten(const ExMatrix& Y) {
    std::vector<GiNaC::ex> out;
    for (const auto& row : Y) out.insert(out.end(), row.begin(), row.end());
    return out;
}

}  // namespace eomgen::test
