// starling-plugin-manifest: writes the manifest of a plugin library (plugin_manifest.hpp), so
// that `starling` registers the plugin's components without opening it and opens it only when
// one of them is used. The build runs it after linking each built-in plugin that asks for one.
//
//   starling-plugin-manifest LIBRARY [OUTPUT]   (OUTPUT: lib<name>.manifest.json next to it)

#include "starling/core/error.hpp"
#include "starling/core/plugin_manifest.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3 || std::string(argv[1]) == "--help") {
        std::cerr << "usage: starling-plugin-manifest LIBRARY [OUTPUT]\n"
                     "writes what the plugin LIBRARY registers to OUTPUT (default: "
                     "lib<name>.manifest.json next to it)\n";
        return argc == 2 ? 0 : 2;
    }
    const std::filesystem::path library = argv[1];
    const std::filesystem::path output =
        argc == 3 ? std::filesystem::path(argv[2]) : starling::manifest_path_for(library);
    try {
        const nlohmann::json manifest = starling::make_plugin_manifest(library);
        // Written whole, then renamed: a reader never sees half a manifest.
        const std::filesystem::path partial = output.string() + ".partial";
        {
            std::ofstream out(partial);
            out << manifest.dump(1) << "\n";
            if (!out.flush())
                throw starling::Error(fmt::format("{}: cannot be written", partial.string()));
        }
        std::filesystem::rename(partial, output);
    } catch (const std::exception& e) {
        std::cerr << "starling-plugin-manifest: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
