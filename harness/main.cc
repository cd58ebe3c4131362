#include "harness/cli/cli.h"

int main(int argc, char** argv) { return solobench::cli::Main(argc, argv); }
