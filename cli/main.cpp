// auvtune: simulate · tune · compare · reproduce (see README.md).
#include "cli/cli.hpp"

int main(int argc, char** argv) { return auvtune::run_cli(argc, argv); }
