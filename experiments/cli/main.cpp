#include "experiments/cli/commands.hpp"

int main(int argc, char** argv) { return strm::cli::run(argc, argv); }
