/* the fixture of tests/regress/layering-check.sh: a solver, allowed to use the model */
#include "shape.h"
