// ModuleWriter: sections, interned types and constants, std140 layout.
//
// Design: every SPIR-V type or constant is created on first use and appended to the
// `globals` section, after whatever it depends on, so the section is always in a valid
// declaration order. Types are deduplicated by their operand list (SPIR-V forbids two
// identical non-aggregate type declarations); structs are nominal (one id per IR struct).
// Cg matrices (R rows x C cols, M[i] = row i) become R columns of C-vectors, like the
// GLSL backend's matCxR-in-column-terms (docs/matrices.md): M[i] is column i here.
// std140: scalars 4, vec2 8, vec3/vec4 16 aligned; matrices and array elements are
// rounded up to 16 bytes; structs align to 16 and round their size up to 16.
#include "base/pointer_set.h"

#include "spirv_internal.h"

#include "ir/constant_fold.h"

#include <cstring>
#include <unordered_set>

namespace cgc::spirv {

using namespace cgc::ir;

void emitOp(Words& out, spv::Op op, const std::vector<uint32_t>& operands) {
    out.push_back((uint32_t(operands.size() + 1) << 16) | uint32_t(op));
    out.insert(out.end(), operands.begin(), operands.end());
}

void appendString(std::vector<uint32_t>& operands, const std::string& s) {
    size_t n = s.size() / 4 + 1;
    std::vector<uint32_t> w(n, 0);
    std::memcpy(w.data(), s.data(), s.size());
    operands.insert(operands.end(), w.begin(), w.end());
}

void ModuleWriter::name(uint32_t target, const std::string& n) {
    if (n.empty()) return;
    std::vector<uint32_t> ops{target};
    appendString(ops, n);
    emitOp(names, spv::OpName, ops);
}

// A repeated local name (every function's parameter `x`) gets a numbered suffix here, counted
// per name. SPIRV-Tools' validator names every id through its FriendlyNameMapper, which tries
// "x_0", "x_1", ... in turn for each repeat: quadratic, 8 s for 3000 functions with a
// parameter `x`. Module-scope names (uniforms, samplers, types) stay exact: cgrender and
// other tools look them up.
void ModuleWriter::localName(uint32_t target, const std::string& n) {
    if (n.empty()) return;
    std::string unique = n;
    if (auto [it, fresh] = localNames_.try_emplace(n, 0); !fresh) {
        do unique = n + "_" + std::to_string(++it->second);
        while (localNames_.count(unique));
        localNames_.emplace(unique, 0);
    }
    name(target, unique);
}

void ModuleWriter::memberName(uint32_t t, uint32_t member, const std::string& n) {
    std::vector<uint32_t> ops{t, member};
    appendString(ops, n);
    emitOp(names, spv::OpMemberName, ops);
}

void ModuleWriter::decorate(uint32_t target, spv::Decoration d, std::vector<uint32_t> extra) {
    std::vector<uint32_t> ops{target, uint32_t(d)};
    ops.insert(ops.end(), extra.begin(), extra.end());
    emitOp(decorations, spv::OpDecorate, ops);
}

void ModuleWriter::memberDecorate(uint32_t t, uint32_t member, spv::Decoration d,
                                  std::vector<uint32_t> extra) {
    std::vector<uint32_t> ops{t, member, uint32_t(d)};
    ops.insert(ops.end(), extra.begin(), extra.end());
    emitOp(decorations, spv::OpMemberDecorate, ops);
}

bool ModuleWriter::isRelaxedType(const Type* t) {
    while (t->isPointer() || t->isArray()) t = t->element();
    if (!t->isScalar() && !t->isVector() && !t->isMatrix()) return false;
    return t->scalarKind() == ScalarKind::Half || t->scalarKind() == ScalarKind::Fixed;
}

void ModuleWriter::relax(uint32_t target, const Type* t) {
    if (!relaxedPrecision || !isRelaxedType(t) || !relaxed_.insert(target).second) return;
    decorate(target, spv::DecorationRelaxedPrecision);
}

uint32_t ModuleWriter::cachedType(spv::Op op, std::vector<uint32_t> operands) {
    std::vector<uint32_t> key{uint32_t(op)};
    key.insert(key.end(), operands.begin(), operands.end());
    auto it = typeCache_.find(key);
    if (it != typeCache_.end()) return it->second;
    uint32_t r = id();
    operands.insert(operands.begin(), r);
    emitOp(globals, op, operands);
    typeCache_[key] = r;
    return r;
}

uint32_t ModuleWriter::voidType() {
    return cachedType(spv::OpTypeVoid, {});
}
uint32_t ModuleWriter::boolType() {
    return cachedType(spv::OpTypeBool, {});
}
uint32_t ModuleWriter::floatType() {
    return cachedType(spv::OpTypeFloat, {32});
}
uint32_t ModuleWriter::intType(bool s) {
    return cachedType(spv::OpTypeInt, {32, s ? 1u : 0u});
}
uint32_t ModuleWriter::vectorType(uint32_t c, int n) {
    return n == 1 ? c : cachedType(spv::OpTypeVector, {c, uint32_t(n)});
}
uint32_t ModuleWriter::pointerType(spv::StorageClass sc, uint32_t pointee) {
    return cachedType(spv::OpTypePointer, {uint32_t(sc), pointee});
}
uint32_t ModuleWriter::functionType(uint32_t ret, const std::vector<uint32_t>& params) {
    std::vector<uint32_t> ops{ret};
    ops.insert(ops.end(), params.begin(), params.end());
    return cachedType(spv::OpTypeFunction, ops);
}
uint32_t ModuleWriter::structType(const std::vector<uint32_t>& members) {
    uint32_t r = id();
    std::vector<uint32_t> ops{r};
    ops.insert(ops.end(), members.begin(), members.end());
    emitOp(globals, spv::OpTypeStruct, ops);
    return r;
}

uint32_t ModuleWriter::cachedStruct(uint32_t a, uint32_t b) {
    return cachedType(spv::OpTypeStruct, {a, b});
}

spv::StorageClass ModuleWriter::storageClass(const Type* p) const {
    switch (p->addressSpace()) {
    case AddressSpace::Function:
        return spv::StorageClassFunction;
    case AddressSpace::Private:
        return spv::StorageClassPrivate;
    case AddressSpace::Uniform:
        return isSamplerLike(p->element()) ? spv::StorageClassUniformConstant
                                           : spv::StorageClassUniform;
    case AddressSpace::Input:
        return spv::StorageClassInput;
    case AddressSpace::Output:
        return spv::StorageClassOutput;
    }
    return spv::StorageClassFunction;
}

uint32_t ModuleWriter::type(const Type* t) {
    auto it = irTypes_.find(t);
    if (it != irTypes_.end()) return it->second;
    uint32_t r = 0;
    auto scalarOf = [&](ScalarKind k) {
        switch (k) {
        case ScalarKind::Bool:
            return boolType();
        case ScalarKind::Int:
            return intType(true);
        case ScalarKind::UInt:
            return intType(false);
        default:
            return floatType();
        }
    };
    switch (t->kind()) {
    case Type::Kind::Void:
        r = voidType();
        break;
    case Type::Kind::Scalar:
        r = scalarOf(t->scalarKind());
        break;
    case Type::Kind::Vector:
        r = vectorType(scalarOf(t->scalarKind()), t->vectorSize());
        break;
    case Type::Kind::Matrix:
        r = cachedType(spv::OpTypeMatrix,
                       {vectorType(floatType(), t->cols()), uint32_t(t->rows())});
        break;
    case Type::Kind::Array:
        r = cachedType(spv::OpTypeArray, {type(t->element()), constUInt(t->arrayLength())});
        break;
    case Type::Kind::Struct: {
        // Sampler members are not part of the SPIR-V struct: each becomes a UniformConstant
        // variable of its own (printer.cpp); the other members keep their order.
        std::vector<uint32_t> members;
        std::vector<int>& map = memberIndex_[t];
        for (const StructMember& m : t->members()) {
            if (isSamplerLike(m.type)) {
                map.push_back(-1);
                continue;
            }
            map.push_back(int(members.size()));
            members.push_back(type(m.type));
        }
        r = structType(members);
        name(r, t->structName());
        for (size_t i = 0; i < t->members().size(); ++i)
            if (map[i] >= 0) memberName(r, uint32_t(map[i]), t->members()[i].name);
        break;
    }
    case Type::Kind::Sampler: {
        spv::Dim dim = spv::Dim2D;
        uint32_t arrayed = isArraySamplerDim(t->samplerDim()) ? 1 : 0, ms = 0;
        switch (t->samplerDim()) {
        case SamplerDim::Dim1D:
        case SamplerDim::Dim1DArray:
            dim = spv::Dim1D;
            capabilities.insert(spv::CapabilitySampled1D);
            break;
        case SamplerDim::CubeArray:
            dim = spv::DimCube;
            capabilities.insert(spv::CapabilitySampledCubeArray);
            break;
        case SamplerDim::Buffer:
            dim = spv::DimBuffer;
            capabilities.insert(spv::CapabilitySampledBuffer);
            break;
        case SamplerDim::Dim2DMS:
        case SamplerDim::Dim2DMSArray:
            ms = 1;
            break;
        case SamplerDim::Dim3D:
            dim = spv::Dim3D;
            break;
        case SamplerDim::Cube:
            dim = spv::DimCube;
            break;
        default:
            break;
        }
        uint32_t depth = t->isShadowSampler() ? 1 : 0;
        // The sampled type: float, or a 32-bit int / uint for an isampler / usampler.
        uint32_t sampled = t->texelKind() == ScalarKind::Float
                               ? floatType()
                               : intType(t->texelKind() == ScalarKind::Int);
        uint32_t image = cachedType(spv::OpTypeImage, {sampled, uint32_t(dim), depth, arrayed, ms,
                                                       1, uint32_t(spv::ImageFormatUnknown)});
        // A samplerBUF is a uniform texel buffer: the image itself, read by OpImageFetch.
        r = dim == spv::DimBuffer ? image : cachedType(spv::OpTypeSampledImage, {image});
        break;
    }
    case Type::Kind::Pointer:
        r = pointerType(storageClass(t), type(t->element()));
        break;
    case Type::Kind::String:
        r = voidType();
        break; // rejected by canGenerate
    }
    irTypes_[t] = r;
    return r;
}

uint32_t ModuleWriter::cachedConst(spv::Op op, uint32_t t, std::vector<uint32_t> operands) {
    std::vector<uint32_t> key{uint32_t(op), t};
    key.insert(key.end(), operands.begin(), operands.end());
    auto it = constCache_.find(key);
    if (it != constCache_.end()) return it->second;
    uint32_t r = id();
    operands.insert(operands.begin(), {t, r});
    emitOp(globals, op, operands);
    constCache_[key] = r;
    return r;
}

uint32_t ModuleWriter::constFloat(float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    return cachedConst(spv::OpConstant, floatType(), {bits});
}
uint32_t ModuleWriter::constInt(int32_t v) {
    return cachedConst(spv::OpConstant, intType(true), {uint32_t(v)});
}
uint32_t ModuleWriter::constUInt(uint32_t v) {
    return cachedConst(spv::OpConstant, intType(false), {v});
}
uint32_t ModuleWriter::constBool(bool v) {
    return cachedConst(v ? spv::OpConstantTrue : spv::OpConstantFalse, boolType(), {});
}
uint32_t ModuleWriter::constComposite(uint32_t t, const std::vector<uint32_t>& parts) {
    return cachedConst(spv::OpConstantComposite, t, parts);
}

namespace {
uint32_t scalarConst(ModuleWriter& w, ScalarKind k, double v) {
    switch (k) {
    case ScalarKind::Bool:
        return w.constBool(v != 0);
    case ScalarKind::Int:
        return w.constInt(intValue(v)); // the component's exact value (constant_fold.h)
    case ScalarKind::UInt:
        return w.constUInt(integerBits(v));
    default:
        return w.constFloat(toFloat32(v));
    }
}
} // namespace

uint32_t ModuleWriter::constant(const Constant* c) {
    const Type* t = c->type();
    const auto& comp = c->components();
    if (t->isScalar()) return scalarConst(*this, t->scalarKind(), comp.at(0));
    if (t->isVector()) {
        std::vector<uint32_t> parts;
        for (double d : comp) parts.push_back(scalarConst(*this, t->scalarKind(), d));
        return constComposite(type(t), parts);
    }
    // Matrix: row i (row-major components) is SPIR-V column i.
    std::vector<uint32_t> cols;
    uint32_t colType = vectorType(floatType(), t->cols());
    for (int r = 0; r < t->rows(); ++r) {
        std::vector<uint32_t> parts;
        for (int k = 0; k < t->cols(); ++k)
            parts.push_back(constFloat(toFloat32(comp.at(size_t(r * t->cols() + k)))));
        cols.push_back(constComposite(colType, parts));
    }
    return constComposite(type(t), cols);
}

uint32_t ModuleWriter::splatConst(const Type* t, double v) {
    uint32_t s = scalarConst(*this, t->scalarKind(), v);
    if (t->isScalar()) return s;
    if (t->isVector()) return constComposite(type(t), std::vector<uint32_t>(t->vectorSize(), s));
    uint32_t col =
        constComposite(vectorType(floatType(), t->cols()), std::vector<uint32_t>(t->cols(), s));
    return constComposite(type(t), std::vector<uint32_t>(t->rows(), col));
}

uint32_t ModuleWriter::undef(const Type* t) {
    auto it = undefs_.find(t);
    if (it != undefs_.end()) return it->second;
    uint32_t ty = type(t);
    uint32_t r = id();
    emitOp(globals, spv::OpUndef, {ty, r});
    undefs_[t] = r;
    return r;
}

int ModuleWriter::memberIndex(const Type* st, int member) {
    type(st);
    return memberIndex_.at(st).at(size_t(member));
}

// Both walks go through struct members only, and visit each struct type once (`searched`:
// structs whose search ended without a match), so a struct built by doubling
// (`struct S2 { S1 a, b; }`) costs one visit per distinct type, not per path.
static bool holdsSamplerMember(const Type* t, PointerSet<Type>& searched) {
    if (!t->isStruct() || !searched.insert(t)) return false;
    for (const StructMember& m : t->members())
        if (isSamplerLike(m.type) || holdsSamplerMember(m.type, searched)) return true;
    return false;
}

static bool holdsDataMember(const Type* t, PointerSet<Type>& searched) {
    if (!t->isStruct()) return !isSamplerLike(t);
    if (!searched.insert(t)) return false;
    for (const StructMember& m : t->members())
        if (holdsDataMember(m.type, searched)) return true;
    return false;
}

bool ModuleWriter::hasSamplerMember(const Type* t) {
    PointerSet<Type> searched;
    return holdsSamplerMember(t, searched);
}

bool ModuleWriter::hasDataMember(const Type* t) {
    PointerSet<Type> searched;
    return holdsDataMember(t, searched);
}

static uint32_t roundUp(uint32_t v, uint32_t a) {
    return (v + a - 1) / a * a;
}

// 32-bit offsets cannot wrap: sema bounds every type and all uniforms together to 1 GiB by an
// upper bound of this layout (src/sema/type_limits.h, C1123).
Layout ModuleWriter::layout(const Type* t) {
    auto it = layouts_.find(t);
    if (it != layouts_.end()) return it->second;
    Layout l;
    switch (t->kind()) {
    case Type::Kind::Scalar:
        l = {4, 4};
        break;
    case Type::Kind::Vector: {
        int n = t->vectorSize();
        l = {uint32_t(4 * n), n == 2 ? 8u : 16u};
        break;
    }
    case Type::Kind::Matrix:
        l = {uint32_t(16 * t->rows()), 16};
        break;
    case Type::Kind::Array: {
        Layout e = layout(t->element());
        uint32_t stride = roundUp(roundUp(e.size, e.align), 16);
        l = {stride * uint32_t(t->arrayLength()), 16};
        uint32_t ty = type(t);
        if (strided_.insert(ty).second) decorate(ty, spv::DecorationArrayStride, {stride});
        break;
    }
    case Type::Kind::Struct: {
        uint32_t ty = type(t);
        bool first = strided_.insert(ty).second;
        uint32_t off = 0, align = 16;
        for (size_t i = 0; i < t->members().size(); ++i) {
            const Type* mt = t->members()[i].type;
            int mi = memberIndex(t, int(i));
            if (mi < 0) continue;
            Layout ml = layout(mt);
            off = roundUp(off, ml.align);
            if (first) decorateMember(ty, uint32_t(mi), mt, off);
            off += ml.size;
            align = std::max(align, ml.align);
        }
        l = {roundUp(off, align), align};
        break;
    }
    default:
        l = {4, 4};
        break;
    }
    layouts_[t] = l;
    return l;
}

uint32_t ModuleWriter::uniformStorageType(const ir::Instruction* g) {
    const Type* t = g->type()->element();
    if (!boolUniforms.count(g)) return type(t);
    uint32_t u = intType(false);
    return t->isVector() ? vectorType(u, t->vectorSize()) : u;
}

void ModuleWriter::decorateMember(uint32_t s, uint32_t member, const Type* t, uint32_t offset) {
    memberDecorate(s, member, spv::DecorationOffset, {offset});
    const Type* e = t;
    while (e->isArray()) e = e->element();
    if (e->isMatrix()) {
        memberDecorate(s, member, spv::DecorationColMajor);
        memberDecorate(s, member, spv::DecorationMatrixStride, {16});
    }
}

} // namespace cgc::spirv
