#include "docks/axis_ticks.h"

#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace studio {

RoundTicks roundTicks(double low, double high, int maxIntervals) {
    if (!std::isfinite(low) || !std::isfinite(high)) low = 0, high = 1;
    if (high < low) std::swap(low, high);
    if (high - low < 1e-12) {  // a flat plot: a unit around its value
        low -= 0.5;
        high += 0.5;
    }
    maxIntervals = std::max(1, maxIntervals);
    const double raw = (high - low) / maxIntervals;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    RoundTicks t;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        t.step = m * power;
        // The range in whole steps: a step that needs more intervals than allowed is too small.
        t.low = std::floor(low / t.step + 1e-9) * t.step;
        t.high = std::ceil(high / t.step - 1e-9) * t.step;
        if (std::lround((t.high - t.low) / t.step) <= maxIntervals) break;
    }
    t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(t.step) + 1e-9)));
    // -0 prints as "-0": a range ending at zero ends at +0.
    if (t.low == 0) t.low = 0;
    if (t.high == 0) t.high = 0;
    return t;
}

void setRoundTicks(QValueAxis* axis, double low, double high, int maxIntervals) {
    const RoundTicks t = roundTicks(low, high, maxIntervals);
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0);
    axis->setTickInterval(t.step);
    axis->setLabelFormat(QStringLiteral("%.") + QString::number(t.decimals) + QStringLiteral("f"));
    axis->setRange(t.low, t.high);
}

}  // namespace studio
