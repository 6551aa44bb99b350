// math/Vec.h: the vector put together in a register is Vec2(a, b) to the bit.
#include <QTest>

#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "math/Vec.h"

class TestVec : public QObject {
    Q_OBJECT
  private slots:
    void packedIsTheConstructorToTheBit() {
        const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
        const double inf = std::numeric_limits<double>::infinity();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const std::vector<double> xs = {0.0,
                                        -0.0,
                                        1.0,
                                        -2.5,
                                        1e-300,
                                        -1e300,
                                        inf,
                                        -inf,
                                        nan,
                                        -nan,
                                        std::numeric_limits<double>::denorm_min(),
                                        std::numeric_limits<double>::signaling_NaN()};
        for (double a : xs)
            for (double b : xs) {
                const sa::Vec2 p = sa::packed(a, b), v(a, b);
                QCOMPARE(bits(p(0)), bits(v(0)));
                QCOMPARE(bits(p(1)), bits(v(1)));
            }
    }
};

QTEST_APPLESS_MAIN(TestVec)
#include "test_vec.moc"
