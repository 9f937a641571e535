#pragma once
// Plot axes ticked at round values: a step of 1, 2 or 5 times a power of ten, the range widened to
// whole steps, so that a weight axis reads 1, 0.5, 0, -0.5 and not 1.11, 0.74, 0.38.
#include <QString>

class QValueAxis;

namespace studio {

struct RoundTicks {
    double low = 0, high = 1, step = 0.5;
    int decimals = 1;  // enough to print every tick exactly
};

// The round ticks covering [low, high] with at most `maxIntervals` steps.
RoundTicks roundTicks(double low, double high, int maxIntervals = 6);
// Sets `axis` to the range and the ticks of roundTicks(low, high), its labels with their decimals.
void setRoundTicks(QValueAxis* axis, double low, double high, int maxIntervals = 6);

}  // namespace studio
