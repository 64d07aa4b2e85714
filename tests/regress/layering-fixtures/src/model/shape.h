/* the model: a solver and a header of no folder are not its to use (both reported) */
#ifndef SHAPE_H
#define SHAPE_H
#include "solve.h"
#include "nowhere.h"
#endif
