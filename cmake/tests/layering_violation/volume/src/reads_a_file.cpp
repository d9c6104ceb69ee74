#include "tptd/io/read_volume.h"  // volume may not depend on io
