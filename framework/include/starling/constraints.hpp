#pragma once
// Moved to starling/core/constraints.hpp (0.2): this header keeps plugins written against 0.1.0
// building, and goes in 0.3.
#include "starling/core/constraints.hpp"
