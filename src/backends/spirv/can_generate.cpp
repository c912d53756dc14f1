// canGenerate: what SPIR-V for Vulkan cannot express, reported (C3600-C3699, docs/spirv.md)
// before emitting, so the printer never produces a module that fails validation. It changes
// nothing: the pipeline inlines sampler-array helpers first (spirv_backend.h).
#include "spirv_internal.h"

#include "ir/passes/matrices_as_row_arrays.h"
#include "ir/passes/shadow_samplers.h"
#include "ir/passes/unroll_loops.h"
#include "ir/semantics.h"

namespace cgc::spirv {

using namespace cgc::ir;

namespace {

class Checker {
public:
    Checker(const Module& m, const Profile& p, DiagnosticEngine& d) : m(m), p(p), d(d) {}
    const Module& m;
    const Profile& p;
    DiagnosticEngine& d;
    bool ok = true;
    std::set<const Type*> seen;

    [[gnu::cold]] void error(const char* code, SourceLoc loc, const std::string& msg) {
        d.error(code, loc, "SPIR-V: " + msg);
        ok = false;
    }

    // Types any value may have.
    void type(const Type* t, SourceLoc loc) {
        if (!t || !seen.insert(t).second) return;
        switch (t->kind()) {
        case Type::Kind::Matrix:
            if (passes::isBoolMatrix(t)) // arrays of bool rows (ir/passes/matrices_as_row_arrays.h)
                break;
            if (!isFloatKind(t->scalarKind()))
                error("C3602", loc, "non-float matrix type " + t->str() + " is not supported");
            else if (t->rows() < 2 || t->cols() < 2)
                error("C3602", loc, "matrix type " + t->str() + " is not supported");
            break;
        case Type::Kind::Array:
            if (t->arrayLength() <= 0) error("C3606", loc, "unsized array " + t->str());
            if (ModuleWriter::hasSamplerMember(t->element()))
                error("C3604", loc,
                      "arrays of structs with sampler members (" + t->str() +
                          ") are not supported");
            if (t->element()->isArray() && isSamplerArray(t->element()))
                error("C3604", loc, "arrays of arrays of samplers are not supported");
            type(t->element(), loc);
            break;
        case Type::Kind::Struct:
            for (const StructMember& mem : t->members()) type(mem.type, loc);
            break;
        case Type::Kind::Sampler:
            if (t->samplerDim() == SamplerDim::Generic)
                error("C3601", loc, "generic sampler type is not supported");
            break;
        case Type::Kind::String:
            error("C3610", loc, "string values are not supported");
            break;
        case Type::Kind::Pointer:
            type(t->element(), loc);
            break;
        default:
            break;
        }
    }

    static bool isBoolScalarOrVector(const Type* t) {
        return (t->isScalar() || t->isVector()) && t->scalarKind() == ScalarKind::Bool;
    }
    std::set<const Value*> boolUniforms; // read only by whole loads

    bool containsBool(const Type* t) {
        return typeHolds(
            t, [](const Type* x) { return x->isNumeric() && x->scalarKind() == ScalarKind::Bool; });
    }

    void global(const Instruction* g) {
        const Type* t = g->type()->element();
        type(t, g->loc());
        if (isSamplerArray(t) && g->space() != AddressSpace::Uniform) samplerArrayUse(g->loc());
        if (ModuleWriter::hasSamplerMember(t) && g->space() != AddressSpace::Uniform)
            samplerStructUse(g->loc(), t);
        switch (g->space()) {
        case AddressSpace::Uniform:
            // A bool or boolN uniform is a uint member of the block, read whole (below).
            if (isBoolScalarOrVector(t))
                boolUniforms.insert(g);
            else if (containsBool(t))
                error("C3603", g->loc(),
                      "bool uniform '" + g->name() +
                          "' is not supported inside an array or struct (a bool or boolN "
                          "uniform is)");
            break;
        case AddressSpace::Input:
        case AddressSpace::Output:
            interfaceVar(g, t);
            break;
        case AddressSpace::Private:
            if (!g->operands().empty() && g->operand(0)->valueKind() != Value::Kind::Constant)
                error("C3608", g->loc(),
                      "non-constant initializer of global '" + g->name() + "' is not supported");
            break;
        default:
            break;
        }
    }

    void interfaceVar(const Instruction* g, const Type* t) {
        const InterfaceInfo& info = g->interface();
        bool in = g->space() == AddressSpace::Input;
        auto want = [&](bool good, const char* what) {
            if (!good)
                error("C3605", g->loc(),
                      "interface variable '" + g->name() + "' (" + info.semantic + ") must be " +
                          what);
        };
        bool isF4 = t->isVector() && t->vectorSize() == 4 && isFloatKind(t->scalarKind());
        bool isF = t->isScalar() && isFloatKind(t->scalarKind());
        // made by lowering per gp4gp / gp5tcp / gp5tep (lower_geometry.cpp,
        // lower_tessellation.cpp)
        if (m.stage() == Stage::Geometry || isTessellationStage(m.stage())) {
            if (info.builtin != BuiltinVar::None) return;
        }
        switch (info.builtin) {
        case BuiltinVar::Position:
            want(!in && m.stage() == Stage::Vertex && isF4, "a float4 vertex output");
            return;
        case BuiltinVar::PointSize:
            want(!in && m.stage() == Stage::Vertex && isF, "a float vertex output");
            return;
        case BuiltinVar::FragCoord:
            want(in && m.stage() == Stage::Fragment && isF4, "a float4 fragment input");
            return;
        case BuiltinVar::FragDepth:
            want(!in && m.stage() == Stage::Fragment && isF, "a float fragment output");
            return;
        case BuiltinVar::FrontFacing:
            want(in && m.stage() == Stage::Fragment && t->isScalar(), "a scalar fragment input");
            return;
        case BuiltinVar::ClipDistance: // made by ClipDistances, after this check
        case BuiltinVar::PrimitiveId:
        case BuiltinVar::Layer:
        case BuiltinVar::ViewportIndex:
        case BuiltinVar::InvocationId:
        case BuiltinVar::TessCoord:
        case BuiltinVar::TessLevelOuter:
        case BuiltinVar::TessLevelInner:
            return;
        case BuiltinVar::None:
            break;
        }
        // CLPn / CLPV: one element of the ClipDistance built-in (ClipDistances pass); a
        // geometry program's CLPn too (docs/geometry.md).
        if (!in && (m.stage() == Stage::Vertex || m.stage() == Stage::Geometry) &&
            (clipDistanceIndex(info.semantic) >= 0 || info.semantic == "CLPV")) {
            want(t->isScalar() || t->isVector(),
                 info.semantic == "CLPV" ? "a float4 vertex output" : "a float vertex output");
            return;
        }
        if (t->isStruct() || containsBool(t)) {
            want(false, "numeric (struct and bool interface variables are not supported)");
            return;
        }
        if (interfaceLocation(m, g) < 0) want(false, "at a known location");
    }

    // An array of samplers is one UniformConstant variable: it can only be indexed
    // (`layers[i]`, an access chain), never copied, passed, returned or stored as a whole.
    void samplerArrayUse(SourceLoc loc) {
        error("C3604", loc,
              "an array of samplers can only be indexed (NAME[i] in a texture lookup); it "
              "cannot be copied, passed to a function, returned or declared outside the "
              "uniforms");
    }

    // A uniform struct with sampler members is split (each sampler member a variable of its
    // own): it can only be accessed member by member, never used as a whole value.
    void samplerStructUse(SourceLoc loc, const Type* t) {
        error("C3604", loc,
              "struct " + t->str() +
                  " has sampler members: it can only be used member by member (u.member), not "
                  "copied, passed to a function, returned or declared outside the uniforms");
    }

    static bool isUniformGlobal(const Value* v) {
        return v->valueKind() == Value::Kind::Instruction &&
               static_cast<const Instruction*>(v)->op() == Op::Var &&
               v->type()->addressSpace() == AddressSpace::Uniform;
    }

    void instruction(const Instruction* i, const std::set<const Value*>& frontFacing) {
        type(i->type(), i->loc());
        // The whole-array value may only come from loading the uniform, and only be indexed.
        if (isSamplerArray(i->type()) && !(i->op() == Op::Load && isUniformGlobal(i->operand(0))))
            samplerArrayUse(i->loc());
        if (i->type()->isPointer() && isSamplerArray(i->type()->element()) && i->op() != Op::Access)
            samplerArrayUse(i->loc());
        {
            const Type* rt = i->type();
            if (ModuleWriter::hasSamplerMember(rt))
                samplerStructUse(i->loc(), rt); // a whole struct value
            else if (rt->isPointer() && ModuleWriter::hasSamplerMember(rt->element()) &&
                     (i->op() != Op::Access || rt->addressSpace() != AddressSpace::Uniform))
                samplerStructUse(i->loc(), rt->element());
        }
        for (const Value* v : i->operands())
            if (boolUniforms.count(v) && i->op() != Op::Load)
                error("C3603", i->loc(),
                      "bool uniform '" + static_cast<const Instruction*>(v)->name() +
                          "' can only be read whole here (copy it to a local first)");
        for (size_t k = 0; k < i->operands().size(); ++k) {
            const Value* v = i->operand(k);
            const Type* st = v->type()->isPointer() ? v->type()->element() : v->type();
            if (ModuleWriter::hasSamplerMember(st) &&
                !(k == 0 && i->op() == Op::Access && v->type()->isPointer()))
                samplerStructUse(i->loc(), st);
            const Type* vt = v->type();
            bool arr = isSamplerArray(vt) || (vt->isPointer() && isSamplerArray(vt->element()));
            bool indexed =
                k == 0 && (i->op() == Op::Access || (i->op() == Op::Load && vt->isPointer()));
            if (arr && !indexed) samplerArrayUse(i->loc());
        }
        for (const Value* v : i->operands()) {
            type(v->type(), i->loc());
            if (frontFacing.count(v) && i->op() != Op::Load)
                error("C3605", i->loc(), "FACE may only be read whole");
        }
        if (i->op() == Op::Discard && m.stage() != Stage::Fragment)
            error("C3607", i->loc(),
                  m.stage() == Stage::Geometry     ? "discard in a geometry program"
                  : isTessellationStage(m.stage()) ? "discard in a tessellation program"
                                                   : "discard in a vertex program");
        if (i->op() == Op::Builtin) {
            std::string why;
            if (!builtinSupported(*i, m.stage(), why)) error("C3611", i->loc(), why);
        }
        if (i->op() == Op::Call && i->callee()->isEntryPoint())
            error("C3612", i->loc(), "the entry point cannot be called");
        for (const Block* b : i->blocks())
            for (const Instruction* sub : b->instructions()) instruction(sub, frontFacing);
    }
};

} // namespace

int interfaceLocation(const Module& m, const Instruction* g) {
    const InterfaceInfo& info = g->interface();
    if (info.location >= 0) return info.location;
    std::string sem = canonicalSemantic(info.semantic);
    std::optional<SemanticInfo> s;
    bool in = g->space() == AddressSpace::Input;
    if (m.stage() == Stage::Vertex && in)
        s = vertexInputSemantic(sem);
    else if (m.stage() == Stage::Fragment && !in)
        s = fragmentOutputSemantic(sem);
    else
        s = varyingSemantic(sem);
    return s ? s->location : -1;
}

bool canGenerate(const Module& m, const Profile& profile, DiagnosticEngine& diags) {
    Checker c(m, profile, diags);
    if (profile.spirvVersion < 0x00010000 || profile.spirvVersion > 0x00010600)
        c.error("C3600", {}, "unsupported SPIR-V version");
    if (!m.entryPoint()) c.error("C3600", {}, "module has no entry point");
    std::set<const Value*> frontFacing;
    for (const Instruction* g : m.globals()) {
        c.global(g);
        if (g->space() == AddressSpace::Input && g->interface().builtin == BuiltinVar::FrontFacing)
            frontFacing.insert(g);
    }
    // Samplers read with and without a shadow comparison (ir/passes/shadow_samplers.h).
    for (const passes::SamplerGroupReport& r : passes::analyzeShadowSamplers(m)) {
        std::string name = r.name.empty() ? "a sampler" : "sampler '" + r.name + "'";
        std::string cmp = builtinName(r.compare->builtin());
        if (r.plain)
            c.error("C3613", r.plain->loc(),
                    name + " is read both with a shadow comparison (\"" + cmp + "\", line " +
                        std::to_string(r.compare->loc().line) + ") and without one (\"" +
                        builtinName(r.plain->builtin()) +
                        "\"): one combined image sampler cannot be both; use two samplers");
        else if (r.aggregate)
            c.error("C3613", r.compare->loc(),
                    "shadow comparison (\"" + cmp +
                        "\") of a sampler in a struct or array is not supported");
    }
    // Sampler indices that stay dynamic after unrolling: valid, but they need a device feature.
    for (const passes::DynamicSamplerIndex& d :
         passes::analyzeDynamicSamplerIndices(m, passes::samplerIndexUnrolling()))
        diags.warning("C3614", d.access->loc(),
                      "SPIR-V: array of samplers" + (d.name.empty() ? "" : " '" + d.name + "'") +
                          " indexed by a non-constant expression needs Vulkan's "
                          "shaderSampledImageArrayDynamicIndexing feature" +
                          passes::dynamicSamplerIndexReason(d, "; "));
    for (const Function* f : m.functions()) {
        c.type(f->returnType(), {});
        for (const Param* p : f->params()) c.type(p->type(), {});
        for (const Instruction* i : f->body()->instructions()) c.instruction(i, frontFacing);
    }
    // Parameters or results that are arrays of samplers or structs with sampler members: the
    // calls are reported above (with their lines); a function no call reaches is reported
    // here, at its first instruction.
    auto samplerAggregate = [](const Type* t) {
        if (t->isPointer()) t = t->element();
        return isSamplerArray(t) || ModuleWriter::hasSamplerMember(t);
    };
    for (const Function* f : m.functions()) {
        if (!c.ok) break;
        bool bad = samplerAggregate(f->returnType());
        for (const Param* p : f->params()) bad = bad || samplerAggregate(p->type());
        const auto& body = f->body()->instructions();
        if (bad)
            c.error("C3604", body.empty() ? SourceLoc{} : body.front()->loc(),
                    "function '" + f->name() +
                        "' takes or returns an array of samplers or a struct with sampler "
                        "members (only indexing and member access are supported)");
    }
    return c.ok;
}

} // namespace cgc::spirv
