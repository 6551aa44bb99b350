#include "math/ClopperPearson.h"

#include <boost/math/distributions/beta.hpp>

#include <stdexcept>

namespace sa {

ProportionInterval clopperPearson(std::size_t k, std::size_t n, double level) {
    if (n == 0 || k > n || !(level > 0.0 && level < 1.0))
        throw std::invalid_argument("clopperPearson: needs n >= 1, k <= n and 0 < level < 1");
    const double alpha = 1.0 - level;
    const auto dk = static_cast<double>(k), dn = static_cast<double>(n);
    ProportionInterval r;
    r.estimate = dk / dn;
    if (k > 0)
        r.lower =
            boost::math::quantile(boost::math::beta_distribution<>(dk, dn - dk + 1.0), alpha / 2);
    if (k < n)
        r.upper = boost::math::quantile(boost::math::beta_distribution<>(dk + 1.0, dn - dk),
                                        1.0 - alpha / 2);
    return r;
}

}  // namespace sa
