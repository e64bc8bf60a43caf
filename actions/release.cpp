// Release is OpenGripper under another name and description (see release.hpp).
#include "actions/release.hpp"
