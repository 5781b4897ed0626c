// Compiled by check_native_flags.sh under sets of flags: only isa_guard.hpp, so that its verdict
// on each set is what is tested.
#include "starling/pagmo/isa_guard.hpp"

int main() {
    return 0;
}
