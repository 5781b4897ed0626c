#include "commands.hpp"

#include <iostream>

namespace starling::cli {

int command_report(const std::vector<std::string>& args, const Registry& registry) {
    (void)args;
    (void)registry;
    std::cerr << "starling report: not built yet\n";
    return 1;
}

}  // namespace starling::cli
