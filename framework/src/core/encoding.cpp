#include "starling/core/encoding.hpp"

#include "starling/core/error.hpp"

namespace starling {

void throw_cannot_encode(const std::string& encoding) {
    throw Error("encoding '" + encoding + "' cannot encode decision vectors (no inverse)");
}

}  // namespace starling
