// The strm command line built against the installed strm::experiments (tests/package/).
#include <strm/experiments/cli/commands.hpp>

int main(int argc, char** argv) { return strm::cli::run(argc, argv); }
