// Whether the robot's centre can move from one point to another among a map's static and
// hidden rectangles, decided exactly: the free space (inside the open bounds, outside every
// closed rectangle inflated by the robot's half-size, as the collision checker inflates
// them) is cut along every rectangle side into open cells, open edges and vertices, each
// wholly free or wholly blocked, and two free pieces are joined when one lies on the
// other's border. A flood fill over that arrangement finds the component of the start.
#pragma once

#include "geometry/exact/primitives.h"
#include "geometry/maps/map.h"

namespace replan::experiments {

// Inside the open room and outside every inflated closed rectangle.
bool centre_is_free(const geometry::Map& map, geometry::Point centre);

// False too when either point is itself blocked.
bool free_space_connects(const geometry::Map& map, geometry::Point from, geometry::Point to);

}  // namespace replan::experiments
