#pragma once
// Config files given on the command line by path or by name: `--world nominal` means
// configs/worlds/nominal.yaml. Both are looked for as runtime::findDataFile does (working
// directory, $DRONEBEE_CONFIG_DIR, the source tree).
#include <string>

namespace dronebee::apps {

/// `given` as a path, else (a bare name: no '/', no ".yaml") configs/`folder`/`given`.yaml.
/// Throws CliError "WHAT 'GIVEN': no such file; looked in ..." naming every place tried.
std::string findConfig(const std::string& given, const std::string& folder, const std::string& what);

}  // namespace dronebee::apps
