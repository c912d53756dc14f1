#include "constant_fold.h"

#include <cfloat>
#include <cmath>
#include <limits>

namespace cgc::ir {

namespace {

constexpr double kTwoTo32 = 4294967296.0;

// v (finite, integral) reduced modulo 2^32 into [0, 2^32). fmod is exact for doubles.
uint32_t reduceModulo32(double v) {
    double m = std::fmod(v, kTwoTo32); // (-2^32, 2^32), exact
    if (m < 0) m += kTwoTo32;          // exact: both are integers below 2^33
    return static_cast<uint32_t>(m);   // in range: defined
}

double boolOf(bool b) {
    return b ? 1.0 : 0.0;
}

} // namespace

uint32_t integerBits(double v) {
    if (!std::isfinite(v)) return 0;
    return reduceModulo32(std::trunc(v));
}

int32_t intValue(double v) {
    return static_cast<int32_t>(integerBits(v)); // modular since C++20
}

double fromBits(ScalarKind k, uint32_t bits) {
    if (k == ScalarKind::Int) return static_cast<double>(static_cast<int32_t>(bits));
    if (k == ScalarKind::Bool) return boolOf(bits != 0);
    return static_cast<double>(bits);
}

double canonicalComponent(ScalarKind k, double v) {
    switch (k) {
    case ScalarKind::Bool:
        return boolOf(v != 0 && !std::isnan(v));
    case ScalarKind::Int:
    case ScalarKind::UInt:
        return fromBits(k, integerBits(v));
    default:
        return v;
    }
}

float toFloat32(double v) {
    if (std::isnan(v)) return std::numeric_limits<float>::quiet_NaN();
    // Values from FLT_MAX up to half an ulp above it round to FLT_MAX; from there on (the tie
    // rounds to even, away from FLT_MAX's odd significand) to infinity.
    const double roundsToInfinity = static_cast<double>(FLT_MAX) + std::ldexp(1.0, 103);
    if (std::fabs(v) >= roundsToInfinity)
        return v > 0 ? std::numeric_limits<float>::infinity()
                     : -std::numeric_limits<float>::infinity();
    if (std::fabs(v) > static_cast<double>(FLT_MAX)) return v > 0 ? FLT_MAX : -FLT_MAX;
    return static_cast<float>(v);
}

double convertComponent(double v, ScalarKind from, ScalarKind to, FoldNote* note) {
    if (to == ScalarKind::Bool) return boolOf(v != 0 && !std::isnan(v));
    if (!isIntegerKind(to)) return v; // to a float kind: exact for every integer component
    if (!isFloatKind(from)) return canonicalComponent(to, v); // int/uint/bool: the bits
    // Float to integer: truncation toward zero; outside the range saturates, NaN is 0.
    double lo = to == ScalarKind::Int ? -2147483648.0 : 0.0;
    double hi = to == ScalarKind::Int ? 2147483647.0 : 4294967295.0;
    double t = std::trunc(v);
    if (std::isnan(v) || t < lo || t > hi) {
        if (note) *note = FoldNote::FloatToIntOutOfRange;
        if (std::isnan(v)) return 0;
        return t < lo ? lo : hi;
    }
    return t == 0 ? 0.0 : t; // no -0 in an integer
}

std::optional<double> foldIntegerBinary(BinaryOp op, ScalarKind k, double a, double b,
                                        FoldNote* note) {
    const bool isSigned = k == ScalarKind::Int;
    const uint32_t ua = integerBits(a), ub = integerBits(b);
    const int32_t sa = static_cast<int32_t>(ua), sb = static_cast<int32_t>(ub);
    auto result = [&](uint32_t bits) { return std::optional<double>(fromBits(k, bits)); };
    auto undefined = [&](FoldNote why) {
        if (note) *note = why;
        return std::optional<double>();
    };
    switch (op) {
    case BinaryOp::Add:
        return result(ua + ub);
    case BinaryOp::Sub:
        return result(ua - ub);
    case BinaryOp::Mul:
        return result(ua * ub);
    case BinaryOp::Div:
    case BinaryOp::Mod: {
        bool div = op == BinaryOp::Div;
        if (ub == 0) return undefined(FoldNote::DivisionByZero);
        if (!isSigned) return result(div ? ua / ub : ua % ub);
        if (sb == -1) return result(div ? 0u - ua : 0u); // INT_MIN / -1 wraps to INT_MIN
        return result(static_cast<uint32_t>(div ? sa / sb : sa % sb)); // truncated, as C
    }
    case BinaryOp::Shl:
    case BinaryOp::Shr:
        if (ub >= 32) return undefined(FoldNote::ShiftOutOfRange); // also negative counts
        if (op == BinaryOp::Shl) return result(ua << ub);
        return result(isSigned ? static_cast<uint32_t>(sa >> ub) : ua >> ub); // C++20: arithmetic
    case BinaryOp::BitAnd:
        return result(ua & ub);
    case BinaryOp::BitOr:
        return result(ua | ub);
    case BinaryOp::BitXor:
        return result(ua ^ ub);
    case BinaryOp::Less:
        return boolOf(isSigned ? sa < sb : ua < ub);
    case BinaryOp::LessEqual:
        return boolOf(isSigned ? sa <= sb : ua <= ub);
    case BinaryOp::Greater:
        return boolOf(isSigned ? sa > sb : ua > ub);
    case BinaryOp::GreaterEqual:
        return boolOf(isSigned ? sa >= sb : ua >= ub);
    case BinaryOp::Equal:
        return boolOf(ua == ub);
    case BinaryOp::NotEqual:
        return boolOf(ua != ub);
    case BinaryOp::LogicalAnd:
        return boolOf(ua != 0 && ub != 0);
    case BinaryOp::LogicalOr:
        return boolOf(ua != 0 || ub != 0);
    }
    return std::nullopt;
}

double foldIntegerUnary(UnaryOp op, ScalarKind k, double a) {
    uint32_t ua = integerBits(a);
    switch (op) {
    case UnaryOp::Negate:
        return fromBits(k, 0u - ua);
    case UnaryOp::BitNot:
        return fromBits(k, ~ua);
    case UnaryOp::LogicalNot:
        return boolOf(ua == 0);
    }
    return 0;
}

double roundToKind(ScalarKind k, double d) {
    if (isFloatKind(k)) return static_cast<double>(toFloat32(d));
    return canonicalComponent(k, d);
}

bool compareComponents(BinaryOp op, double a, double b) {
    switch (op) {
    case BinaryOp::Less:
        return a < b;
    case BinaryOp::LessEqual:
        return a <= b;
    case BinaryOp::Greater:
        return a > b;
    case BinaryOp::GreaterEqual:
        return a >= b;
    case BinaryOp::Equal:
        return a == b;
    default:
        return a != b;
    }
}

bool isFoldableScalarOp(const Instruction* i) {
    if (i->op() != Op::Binary && i->op() != Op::Unary && i->op() != Op::Convert) return false;
    if (!i->type() || !i->type()->isScalar()) return false;
    for (const Value* v : i->operands())
        if (!v->type() || !v->type()->isScalar()) return false;
    if (i->op() == Op::Binary && isFloatKind(i->operand(0)->type()->scalarKind()) &&
        (i->binaryOp() == BinaryOp::Div || i->binaryOp() == BinaryOp::Mod))
        return false;
    return true;
}

bool foldsAsTheTargetComputes(double v) {
    float f = toFloat32(v);
    return std::isfinite(f) && (f == 0 || std::fabs(f) >= FLT_MIN);
}

std::optional<double> foldScalarOp(const Instruction* i, const std::vector<double>& operands) {
    ScalarKind rk = i->type()->scalarKind();
    ScalarKind k = i->operand(0)->type()->scalarKind();
    // A float constant holds its literal's double (0.1); the target holds it in single
    // precision, and so must the operation, or the folded sum of 0.1 and 0.2 would round from
    // a different exact value than the GPU's.
    std::vector<double> v = operands;
    if (isFloatKind(k))
        for (double& d : v) d = static_cast<double>(toFloat32(d));
    // Infinities, NaNs and subnormals: the targets may flush, may not propagate NaN (GLSL),
    // may compute 0 * inf as 0 (D3D-class hardware); the GPU computes them, so folded and
    // unfolded code agree (docs/optimization.md, "Folding").
    if (isFloatKind(k))
        for (double d : v)
            if (!foldsAsTheTargetComputes(d)) return std::nullopt;
    if (i->op() == Op::Convert) {
        FoldNote note = FoldNote::None;
        double c = convertComponent(v[0], k, rk, &note);
        if (note == FoldNote::FloatToIntOutOfRange) return std::nullopt; // undefined there
        return roundToKind(rk, c);
    }
    auto checked = [&](double r) -> std::optional<double> {
        if (isFloatKind(rk) && !foldsAsTheTargetComputes(r)) return std::nullopt;
        return r;
    };
    if (isIntegerKind(k)) {
        if (i->op() == Op::Unary) return foldIntegerUnary(i->unaryOp(), k, v[0]);
        return foldIntegerBinary(i->binaryOp(), k, v[0], v[1]);
    }
    if (i->op() == Op::Unary) {
        switch (i->unaryOp()) {
        case UnaryOp::Negate:
            return checked(roundToKind(k, -v[0]));
        case UnaryOp::LogicalNot:
            return v[0] != 0 ? 0 : 1;
        case UnaryOp::BitNot: // integers only
            return std::nullopt;
        }
        return std::nullopt;
    }
    double a = v[0], b = v[1];
    switch (i->binaryOp()) {
    case BinaryOp::Add:
        return checked(roundToKind(k, a + b));
    case BinaryOp::Sub:
        return checked(roundToKind(k, a - b));
    case BinaryOp::Mul:
        return checked(roundToKind(k, a * b));
    case BinaryOp::Less:
    case BinaryOp::LessEqual:
    case BinaryOp::Greater:
    case BinaryOp::GreaterEqual:
    case BinaryOp::Equal:
    case BinaryOp::NotEqual:
        return compareComponents(i->binaryOp(), a, b);
    case BinaryOp::LogicalAnd:
        return a != 0 && b != 0;
    case BinaryOp::LogicalOr:
        return a != 0 || b != 0;
    case BinaryOp::BitAnd: // on bools (sema allows & | ^ there)
        return k == ScalarKind::Bool ? std::optional<double>(a != 0 && b != 0) : std::nullopt;
    case BinaryOp::BitOr:
        return k == ScalarKind::Bool ? std::optional<double>(a != 0 || b != 0) : std::nullopt;
    case BinaryOp::BitXor:
        return k == ScalarKind::Bool ? std::optional<double>((a != 0) != (b != 0)) : std::nullopt;
    default: // float / and % are not isFoldableScalarOp; shifts are integer-only
        return std::nullopt;
    }
}

} // namespace cgc::ir
