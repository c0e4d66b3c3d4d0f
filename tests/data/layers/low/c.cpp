// Low reaching up: the breach the check must name.
#include "high/b.h"
#include "low/a.h"
