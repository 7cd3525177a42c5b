#include "engine/core/error.h"
// Out-of-line anchor so the module has a translation unit.
