// Push affordances for a robot standing somewhere else: a segment's four push probabilities
// are known in the directions of the base that scanned it (forward +x, left +y, backward -x,
// right -y); a robot facing another way asks for them in its own directions.
#pragma once

#include "core/labels.h"

namespace affmap {

/// The probabilities re-expressed for a robot whose heading is yaw_query_rad (map frame), given
/// the heading of the base that took the scan, yaw_scan_rad. Each asked direction's probability
/// is interpolated linearly in angle between the two nearest scanned directions; lift and grasp
/// do not depend on the heading and are copied.
LabelProbabilities ReorientPushProbabilities(const LabelProbabilities& probabilities,
                                             double yaw_scan_rad, double yaw_query_rad);

}  // namespace affmap
