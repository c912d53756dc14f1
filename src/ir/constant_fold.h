// Target arithmetic on constant components: the one place where cgc turns a double into an
// integer, or computes an integer operator at compile time.
//
// Design notes (why, not what):
// - IR constants keep their components as doubles (ir.h, Constant): every 32-bit int and
//   uint is exactly representable, and float constants must stay doubles until a backend
//   prints them. What was missing was a rule for the integer kinds, so a component of an
//   `int` constant could hold 4294967295 or 3e10 and every backend cast it its own way
//   (`int32_t(4294967295.0)` is undefined behaviour; x86 gives INT_MIN). Now a component of
//   an Int constant is always an integer in [-2^31, 2^31), of a UInt constant an integer in
//   [0, 2^32), of a Bool constant 0 or 1: Module::constant reduces whatever it is given with
//   canonicalComponent, and integerBits/intValue read it back without a range question.
// - Conversions follow the targets (Cg: int is 32-bit two's complement, unsigned 32-bit):
//   int <-> uint reinterpret the bits; float -> int truncates toward zero. A float outside
//   the integer's range has no defined result in GLSL or SPIR-V; cgc's folding saturates
//   (NaN gives 0), which is what D3D10-class GPUs do, and reports it (FoldNote) so the
//   caller can warn (C1092).
// - Integer operators are computed on uint32_t, where C++ defines wrap-around, so there is
//   no signed overflow in the compiler. INT_MIN / -1 is INT_MIN and INT_MIN % -1 is 0 (what
//   two's complement hardware gives). Division or remainder by zero and shift counts of 32
//   or more (or negative) have no defined result on the targets: they are not folded (the
//   GPU computes them, so folded and unfolded code agree) and the caller may warn (C1093).
// - Only float kinds may hold non-integral values; toFloat32 narrows a double without the
//   undefined behaviour of casting an out-of-range double to float.
#pragma once

#include "ir.h"
#include "types.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace cgc::ir {

inline bool isIntegerKind(ScalarKind k) {
    return k == ScalarKind::Int || k == ScalarKind::UInt;
}

// Why a fold did not give the plain mathematical answer.
enum class FoldNote : uint8_t {
    None,
    FloatToIntOutOfRange, // saturated (NaN: 0)
    DivisionByZero,       // not folded
    ShiftOutOfRange,      // not folded (count < 0 or >= 32)
};

// The value a component of kind `k` holds: Int/UInt: the integer reduced modulo 2^32 into the
// kind's range (non-integral values truncated first, NaN and infinities 0); Bool: 0 or 1;
// float kinds: unchanged.
double canonicalComponent(ScalarKind k, double v);

// The 32-bit pattern of an integer or bool component (any double: reduced as above).
uint32_t integerBits(double v);
// The component as a signed 32-bit int (the bits of a UInt reinterpreted).
int32_t intValue(double v);
// The double holding `bits` as a component of kind k (Int: signed, UInt/Bool: unsigned).
double fromBits(ScalarKind k, uint32_t bits);

// v narrowed to a 32-bit float as the target rounds it (outside float's range: +-infinity).
float toFloat32(double v);

// Converts a component from one scalar kind to another as the target's conversion does.
// `note` (optional) receives FloatToIntOutOfRange when a float did not fit the integer.
double convertComponent(double v, ScalarKind from, ScalarKind to, FoldNote* note = nullptr);

// An integer operator of kind k (Int or UInt) on canonical components; nullopt when the
// target leaves the result undefined (by zero, shift count out of range; `note` says which).
// Comparisons and && || give 0/1.
std::optional<double> foldIntegerBinary(BinaryOp op, ScalarKind k, double a, double b,
                                        FoldNote* note = nullptr);
// Negation and ~ of an integer component of kind k; ! gives 0/1.
double foldIntegerUnary(UnaryOp op, ScalarKind k, double a);

// Folding of scalar IR operators on constant operands, as the targets compute them. Used where a
// pass turns operators into constants (UnrollLoops' copies); sema's constant evaluation uses the
// integer rules above.

// A computed component rounded to the representation of kind k: float kinds to single
// precision (toFloat32), integer and bool kinds as canonicalComponent.
double roundToKind(ScalarKind k, double v);

// A comparison op (< <= > >= ==; any other op: !=) of two scalar components (as doubles: ints,
// uints and floats all fit).
bool compareComponents(BinaryOp op, double a, double b);

// Whether a scalar Binary, Unary or Convert instruction on scalar operands folds when its
// operands are constants. Float / and % do not: their results may be non-finite.
bool isFoldableScalarOp(const Instruction* i);

// Whether a float operand or result v is one the folder computes exactly as every target
// does: finite, and zero or normal in single precision. Infinities, NaNs and subnormals are
// left to the GPU (targets may flush subnormals, need not keep NaN, and D3D-class hardware
// gives 0 * inf = 0), so code folded and the same code computed at run time agree.
bool foldsAsTheTargetComputes(double v);

// The folded value of an isFoldableScalarOp instruction whose operands have the values
// `operands`; nullopt where the target leaves the result undefined (integer division by zero,
// shift counts out of range, a float outside the integer's range converted) or may compute it
// otherwise (a float operand or result that is not foldsAsTheTargetComputes), so the caller
// keeps the instruction and the GPU computes it.
std::optional<double> foldScalarOp(const Instruction* i, const std::vector<double>& operands);

} // namespace cgc::ir
