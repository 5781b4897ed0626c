#include "commands.hpp"

#include "starling/algorithms/register.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/problems/register.hpp"

namespace starling::cli {

void register_builtin_components(Registry& registry) {
    registry.set_origin("built-in");
    encodings::register_components(registry);
    algorithms::register_components(registry);
    problems::register_components(registry);
}

}  // namespace starling::cli
