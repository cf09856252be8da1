#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
    CLI::App app{"hawser: static and dynamic analysis of moored vessels"};
    CLI11_PARSE(app, argc, argv);
    return 0;
}
