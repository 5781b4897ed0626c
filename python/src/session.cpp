#include "session.hpp"

#include "starling/algorithms/register.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/core/plugin_loader.hpp"
#include "starling/problems/register.hpp"

namespace starling::python {

Session& Session::instance() {
    static Session session;
    return session;
}

// The components compiled into the module, as the executable registers them
// (apps/starling/builtin_components.cpp).
Session::Session() {
    auto registry = std::make_shared<Registry>();
    registry->set_origin("built-in");
    encodings::register_components(*registry);
    algorithms::register_components(*registry);
    problems::register_components(*registry);
    current_ = std::move(registry);
}

std::shared_ptr<const Registry> Session::registry() const {
    std::lock_guard lock(mutex_);
    return current_;
}

void Session::load_plugin(const std::filesystem::path& file) {
    std::lock_guard lock(mutex_);
    auto next = std::make_shared<Registry>(*current_);
    starling::load_plugin(file, *next);  // leaves `next` as it was when it throws
    current_ = std::move(next);
}

void Session::load_plugins_listed_in(const std::filesystem::path& yaml_file) {
    for (const auto& plugin : plugins_listed_in(yaml_file))
        load_plugin(plugin);
}

}  // namespace starling::python
