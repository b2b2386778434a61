#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) { return slender::cli::run(argc, argv, std::cout, std::cerr); }
