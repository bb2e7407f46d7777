// Thin entry point: everything lives in papilio_cli_lib so tests can drive it.
#include "cli/app.h"

int main(int argc, char** argv) { return papilio::cli::run_cli(argc, argv); }
