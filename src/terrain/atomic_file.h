// Forwarding header: the atomic writer lives in src/common (every library links it there).
// Only src/erode/erode_run.cpp still includes this path; delete this file once it includes
// "src/common/atomic_file.h".
#pragma once

#include "src/common/atomic_file.h"
