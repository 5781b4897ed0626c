#pragma once
// Build identification, for manifests and plugin compatibility checks.

namespace starling {

const char* version();     // the project version, e.g. "0.1.0"
const char* git_commit();  // the commit the build was configured from, or "unknown"
const char* compiler();

}  // namespace starling
