#include "tptd/tptd.h"  // io sees core types only
