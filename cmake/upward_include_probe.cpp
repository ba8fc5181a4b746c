// Built by the test Layers.AnUpwardIncludeFailsToBuild only: the grid layer including the
// explorer, a layer above it. The build must refuse it (the header is not in grid's view).
#include "gridnbv/exploration/explorer.hpp"
