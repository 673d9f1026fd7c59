// Pearson's correlation coefficient, the one the tests' look figures (ink against the paper's height, a
// zoomed page against the magnified one, a laid page against its wove twin) are measured with.
#pragma once

#include <cmath>
#include <vector>

namespace charcoal::testing {

// Of two equally long sample vectors; NaN when either is constant.
inline double pearson(const std::vector<double>& a, const std::vector<double>& b) {
    const double n = double(a.size());
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i)
        ma += a[i], mb += b[i];
    ma /= n, mb /= n;
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

} // namespace charcoal::testing
