// random_chain_writer SEED N_JOINTS FILE: writes random_chain_yaml(SEED, N_JOINTS)
// (support/random_chain.hpp) to FILE, for the generated-code checks, which need
// the model files at build time. Deterministic: the same seed, the same bytes.
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "support/random_chain.hpp"

int main(int argc, char** argv) {
    if (argc != 4) {
        std::cerr << "usage: random_chain_writer SEED N_JOINTS FILE\n";
        return 2;
    }
    const unsigned seed = static_cast<unsigned>(std::strtoul(argv[1], nullptr, 10));
    const int n = std::atoi(argv[2]);
    std::ofstream out(argv[3], std::ios::binary);
    out << eomgen::test::random_chain_yaml(seed, n);
    return out ? 0 : 1;
}
