/* io: the model is not its to use */
#include "shape.h"
