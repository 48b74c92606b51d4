#pragma once
//! atan(k/8), k = 0..8: the table of the fast atan2 (math/fast_trig.hpp) and of its N-lane form
//! (math/simd_lanes.hpp), which repeats its operations bit for bit. Data only (no
//! functions), so the files compiled for another instruction set may include it.
namespace fdyn {
//! atan(k/8) [rad] (exact decimal expansions of the doubles nearest to the true values).
inline constexpr double kAtanEighths[9] = {0.0,
                                           0.12435499454676144,
                                           0.24497866312686414,
                                           0.35877067027057225,
                                           0.4636476090008061,
                                           0.5585993153435624,
                                           0.6435011087932844,
                                           0.7188299996216245,
                                           0.7853981633974483};
}  // namespace fdyn
