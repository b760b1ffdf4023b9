#include "commands.h"

int main(int argc, char** argv) { return ppcbed::RunCli(argc, argv); }
