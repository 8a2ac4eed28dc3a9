#include <iostream>
int main() { std::cerr << "eomgen: command line not built yet\n"; return 2; }
