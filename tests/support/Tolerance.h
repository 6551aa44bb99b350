#pragma once
// Shared comparison helpers for the test suite: one notion of "close enough".

#include <QTest>

#include <cmath>
#include <string>

namespace sa::test {

/// |actual - expected| <= abs + rel * |expected|
inline bool near(double actual, double expected, double abs, double rel = 0.0) {
    return std::abs(actual - expected) <= abs + rel * std::abs(expected);
}

inline std::string describe(double actual, double expected, double abs) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "actual %.15g, expected %.15g, |diff| %.3g > tol %.3g", actual,
                  expected, std::abs(actual - expected), abs);
    return buf;
}

}  // namespace sa::test

/// QVERIFY-style check with a message that shows both numbers.
#define SA_COMPARE_NEAR(actual, expected, tol)                            \
    do {                                                                  \
        const double sa_a_ = (actual), sa_e_ = (expected), sa_t_ = (tol); \
        QVERIFY2(::sa::test::near(sa_a_, sa_e_, sa_t_),                   \
                 (std::string(#actual " vs " #expected ": ") +            \
                  ::sa::test::describe(sa_a_, sa_e_, sa_t_))              \
                     .c_str());                                           \
    } while (0)

/// Expects `expr` to throw sa::ValidationError whose field() is `fieldName`.
#define SA_EXPECT_FIELD_ERROR(expr, fieldName)                                         \
    do {                                                                               \
        bool sa_thrown_ = false;                                                       \
        try {                                                                          \
            expr;                                                                      \
        } catch (const ::sa::ValidationError& sa_err_) {                               \
            sa_thrown_ = true;                                                         \
            QCOMPARE(QString::fromStdString(sa_err_.field()), QString(fieldName));     \
            QVERIFY2(std::string(sa_err_.what()).find(fieldName) != std::string::npos, \
                     sa_err_.what());                                                  \
        }                                                                              \
        QVERIFY2(sa_thrown_, "expected a ValidationError for " fieldName);             \
    } while (0)
