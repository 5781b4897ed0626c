#include "commands.hpp"

#include <iostream>

namespace starling::cli {

int command_stats(const std::vector<std::string>& args, const Registry& registry) {
    (void)args;
    (void)registry;
    std::cerr << "starling stats: not built yet\n";
    return 1;
}

}  // namespace starling::cli
