#pragma once
// What the harnesses share: the rule that a reader may refuse any input with a starling::Error
// (a clear message) and must never do anything else (another exception, a crash, a leak, an
// allocation it cannot make), a scratch file for readers that take a path, and invariants that
// abort when broken.

#include "starling/core/error.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace starling::fuzz {

// A broken promise: libFuzzer (or the replay) reports it as a crash, with the input.
[[noreturn]] inline void broken(const char* what) {
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
}
#define STARLING_FUZZ_CHECK(condition) \
    ((condition) ? (void)0 : ::starling::fuzz::broken(#condition " (" __FILE__ ")"))

// Runs `body`; a starling::Error is a refusal, fine; anything else is a finding.
template <class Body>
void refusals_only(Body&& body) {
    try {
        body();
    } catch (const Error&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not a starling::Error: %s\n", e.what());
        std::abort();
    }
}

// A file of this process's own, holding the input, for readers that take a path.
inline std::filesystem::path scratch_file(std::string_view bytes, const std::string& name) {
    static const std::filesystem::path folder = [] {
        auto f = std::filesystem::temp_directory_path() /
                 ("starling-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(f);
        return f;
    }();
    const auto file = folder / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    return file;
}

// Reads the input a few bytes at a time; past its end, zeros.
class Bytes {
  public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    std::uint32_t u32() {
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i)
            v = (v << 8) | byte();
        return v;
    }
    // A number in [lo, hi].
    double in(double lo, double hi) { return lo + (hi - lo) * (double(u32()) / 4294967295.0); }
    std::string text(std::size_t most) {
        std::string s;
        const std::size_t n = byte() % (most + 1);
        for (std::size_t i = 0; i < n && at_ < size_; ++i)
            s += char(byte());
        return s;
    }

  private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

}  // namespace starling::fuzz
