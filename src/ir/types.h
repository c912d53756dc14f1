// Interned IR types.
//
// One type system serves sema and the IR: Cg's types map one-to-one (half and fixed
// are kept, so a backend can choose precision), and a TypeTable interns them so that
// type equality is pointer equality. Struct types are nominal: each declaration makes
// a distinct type.
//
// Matrices keep Cg's meaning: a `rows x cols` matrix whose M[i] is row i. How a
// backend lays that out is its business (see docs/matrices.md).
#pragma once

#include "base/pointer_set.h"

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <tuple>
#include <unordered_set>
#include <vector>

namespace cgc::ir {

enum class ScalarKind : uint8_t { Bool, Int, UInt, Fixed, Half, Float };
// Sampler dimensions: Cg's sampler1D ... samplerRECT, the array samplers (sampler1DARRAY,
// sampler2DARRAY, samplerCUBEARRAY), buffers (samplerBUF) and multisample 2D textures
// (sampler2DMS, sampler2DMSARRAY). docs/textures.md.
enum class SamplerDim : uint8_t {
    Generic,
    Dim1D,
    Dim2D,
    Dim3D,
    Cube,
    Rect,
    Dim1DArray,
    Dim2DArray,
    CubeArray,
    Buffer,
    Dim2DMS,
    Dim2DMSArray,
};
// builtins.def spelling of a sampler dimension ("1D", "2DARRAY", "BUF", ...; Generic: "");
// samplerDimFromName is its inverse (Generic for an unknown name).
const char* samplerDimName(SamplerDim d);
SamplerDim samplerDimFromName(const std::string& name);
bool isArraySamplerDim(SamplerDim d); // 1D/2D/CUBE arrays and 2DMSARRAY
enum class AddressSpace : uint8_t { Function, Private, Uniform, Input, Output };

class Type;

struct StructMember {
    std::string name;
    const Type* type = nullptr;
    std::string semantic; // binding semantic on the member, upper-cased; may be empty
};

class Type {
public:
    enum class Kind : uint8_t {
        Void,
        Scalar,
        Vector,
        Matrix,
        Array,
        Struct,
        Sampler,
        String,
        Pointer
    };

    Kind kind() const { return kind_; }
    bool isVoid() const { return kind_ == Kind::Void; }
    bool isScalar() const { return kind_ == Kind::Scalar; }
    bool isVector() const { return kind_ == Kind::Vector; }
    bool isMatrix() const { return kind_ == Kind::Matrix; }
    bool isArray() const { return kind_ == Kind::Array; }
    bool isStruct() const { return kind_ == Kind::Struct; }
    bool isSampler() const { return kind_ == Kind::Sampler; }
    bool isPointer() const { return kind_ == Kind::Pointer; }
    bool isNumeric() const { return isScalar() || isVector() || isMatrix(); } // incl. bool

    // Scalar, vector and matrix element kind.
    ScalarKind scalarKind() const { return scalar_; }
    bool isFloatLike() const; // float/half/fixed scalar, vector or matrix
    bool isIntegral() const;  // int/uint scalar or vector
    bool isBoolean() const;   // bool scalar or vector

    int vectorSize() const { return cols_; } // vectors
    int rows() const { return rows_; }       // matrices
    int cols() const { return cols_; }       // matrices
    // Number of scalar components of a scalar (1), vector or matrix.
    int componentCount() const;

    const Type* element() const { return element_; }     // array element, pointee
    int arrayLength() const { return length_; }          // 0 = unsized
    AddressSpace addressSpace() const { return space_; } // pointers

    const std::string& structName() const { return name_; }
    const std::vector<StructMember>& members() const { return members_; }
    int memberIndex(const std::string& name) const; // -1 if absent

    SamplerDim samplerDim() const { return dim_; }
    // What a sampler's lookups return: Float (sampler*), Int (isampler*) or UInt (usampler*).
    ScalarKind texelKind() const { return scalar_; }
    // A depth-compare sampler (GLSL sampler2DShadow, SPIR-V image Depth=1): not a Cg type of
    // its own; the ShadowSamplers pass gives it to samplers used by shadow-compare lookups.
    bool isShadowSampler() const { return kind_ == Kind::Sampler && shadow_; }

    // Cg spelling: float4, half3x3, float[4], struct name, sampler2D, ptr<float4>.
    std::string str() const;

private:
    friend class TypeTable;
    Kind kind_ = Kind::Void;
    ScalarKind scalar_ = ScalarKind::Float;
    uint8_t rows_ = 0, cols_ = 0;
    int length_ = 0;
    const Type* element_ = nullptr;
    AddressSpace space_ = AddressSpace::Function;
    SamplerDim dim_ = SamplerDim::Generic;
    bool shadow_ = false;
    std::string name_;
    std::vector<StructMember> members_;
};

namespace detail {
// `searched`: structs whose search already ended without a match. A struct type reached again
// (`struct S2 { S1 a, b; }`: S1 twice) is not searched again, so the walk visits each distinct
// type once however the types share parts; arrays are followed in a loop, not by recursion.
template <typename Match>
bool typeHoldsOnce(const Type* t, const Match& match, PointerSet<Type>& searched) {
    for (;; t = t->element()) {
        if (match(t)) return true;
        if (!t->isArray()) break;
    }
    if (!t->isStruct() || !searched.insert(t)) return false;
    for (const StructMember& m : t->members())
        if (typeHoldsOnce(m.type, match, searched)) return true;
    return false;
}
} // namespace detail

// True if `match` holds for t or for any type inside it: array elements and struct members,
// at any depth (e.g. "a struct holding an array", "anything holding a sampler").
template <typename Match> bool typeHolds(const Type* t, const Match& match) {
    PointerSet<Type> searched;
    return detail::typeHoldsOnce(t, match, searched);
}

class TypeTable {
public:
    TypeTable();
    TypeTable(const TypeTable&) = delete;
    TypeTable& operator=(const TypeTable&) = delete;

    const Type* voidType() const { return void_; }
    const Type* stringType() const { return string_; }
    const Type* scalar(ScalarKind k);
    const Type* boolType() { return scalar(ScalarKind::Bool); }
    const Type* intType() { return scalar(ScalarKind::Int); }
    const Type* floatType() { return scalar(ScalarKind::Float); }
    // size 1 yields the scalar (Cg treats float1 and float alike).
    const Type* vector(ScalarKind k, int size);
    const Type* matrix(ScalarKind k, int rows, int cols);
    const Type* array(const Type* element, int length);
    const Type* sampler(SamplerDim dim, bool shadow = false, ScalarKind texel = ScalarKind::Float);
    // The same sampler with another dimension (keeps shadow and texel kind).
    const Type* samplerWithDim(const Type* s, SamplerDim dim);
    const Type* pointer(const Type* pointee, AddressSpace space);
    // A new nominal struct type (never deduplicated).
    Type* createStruct(std::string name);
    void setStructMembers(Type* s, std::vector<StructMember> members);

    // Same shape (scalar / vector size / matrix dims) with another element kind.
    const Type* withScalarKind(const Type* t, ScalarKind k);
    // bool vector of a numeric type's shape (result of componentwise comparison).
    const Type* boolLike(const Type* t) { return withScalarKind(t, ScalarKind::Bool); }

private:
    std::deque<Type> storage_;
    const Type* void_ = nullptr;
    const Type* string_ = nullptr;
    std::map<std::tuple<int, int, int, int, const void*, int>, const Type*> interned_;
    const Type* intern(Type t);
    // scalar / vector / matrix by [kind][rows][cols] (rows 0: a vector, cols 1: a scalar),
    // filled on first use: sema and lowering ask for these types all the time, and a lookup
    // in interned_ is a tree walk.
    static constexpr int kScalarKinds = static_cast<int>(ScalarKind::Float) + 1;
    const Type* shapes_[kScalarKinds][5][5] = {};
    const Type* shape(ScalarKind k, int rows, int cols, Type t);
};

const char* scalarKindName(ScalarKind k);     // "float", "half", ...
const char* addressSpaceName(AddressSpace s); // "function", "private", "uniform", "in", "out"
// Spelling of a type for messages; tolerates null.
std::string typeName(const Type* t);
bool isFloatKind(ScalarKind k);

} // namespace cgc::ir
