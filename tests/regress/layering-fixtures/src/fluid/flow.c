/* a fluid file: progress.h of io is allowed, store.h of io is not */
#include "progress.h"
#include "store.h"
