// canGenerate: what the target GLSL version cannot express, reported before printing; it
// changes nothing (the pipeline inlines sampler-array helpers first, glsl_backend.h).
//
// Design: one walk over the globals, the struct types they use and every function
// reachable from the entry point (the only code that is printed). Each distinct problem
// is reported once, at the first place it is seen. Warnings do not make canGenerate
// fail; errors do. Codes (docs/diagnostics.md lists them with the others):
//   C3004  function "tex1D" not supported in this profile (cgc's code): a builtin the
//          version cannot express (rectangle textures on ES, explicit gradients in
//          an ES 1.00 vertex program; an ES 1D lookup is judged as the 2D one
//          Sampler1DAs2D makes of it) or one used in the wrong stage (ddx in a vertex
//          program, ...)
//   C3500  the module's stage does not match the profile, or it has no entry point
//   C3501  a type GLSL (or this version) cannot express: matrices with a dimension of 1,
//          int matrices (bool ones are arrays of rows), non-square matrices as stage inputs/outputs
//          before 1.20 (elsewhere they are arrays of rows there) unless the fixed-function
//          interface passes them one row per built-in (glsl_interface.h), rectangle samplers on ES,
//          untyped samplers, unsized arrays, strings; before 4.30, arrays of arrays of more than
//          65536 elements (smaller ones are flattened) and arrays of arrays as stage
//          inputs/outputs; array samplers before 1.30 / ES 3.00 (cube arrays: 4.00), samplerBUF
//          before 1.40, sampler2DMS / sampler2DMSARRAY before 1.50
//   C3503  discard in a vertex program
//   C3504  integer bitwise / shift operators before GLSL 1.30 / ES 3.00
//   C3505  a function returning an array before GLSL 1.20 (structs holding arrays and
//          non-square matrices are returned through an `out` parameter instead)
//   C3506  render target outputs the version cannot have (COLOR1+ on ES 1.00, > COLOR7)
//   C3507  a stage input/output whose type cannot be an attribute/varying (struct)
//   C3509  a sampler read by shadow-compare lookups and by plain ones (one GLSL sampler is
//          either sampler*Shadow or not), or a compared sampler inside a struct/array
//   C3510  before 4.00 and on ES, an array of samplers indexed by an expression that is
//          not constant once loops are unrolled (ir/passes/unroll_loops.h)
//   C3511  an interpolation modifier (`TEXCOORD0.FLAT`) the version cannot express
//          (checkInterpolationModifiers in glsl_interface.h)
// Choices that need no diagnostic: sampler3D / tex3D on ES 1.00 use GL_OES_texture_3D;
// derivatives on ES 1.00 use GL_OES_standard_derivatives; DEPTH on ES 1.00 uses
// GL_EXT_frag_depth; tex2Dlod in 1.10/1.20 / ES 1.00 fragment programs uses
// GL_ARB_shader_texture_lod / GL_EXT_shader_texture_lod.
#include "base/pointer_set.h"
#include "builtins.h"
#include "glsl_backend.h"
#include "glsl_interface.h"
#include "glsl_pack_emulation.h"
#include "glsl_target.h"
#include "ir/passes/flatten_arrays.h"
#include "ir/passes/matrices_as_row_arrays.h"
#include "ir/passes/shadow_samplers.h"
#include "ir/passes/unroll_loops.h"
#include "ir/semantics.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace cgc::glsl {

using namespace cgc::ir;

namespace {

// The largest one-dimensional array Cg accepts (sema), and so the largest flattened one.
constexpr long long kMaxFlatArray = 65536;

class Checker {
public:
    Checker(const Module& m, const Target& t, DiagnosticEngine& d) : m_(m), t_(t), d_(d) {}

    void run() {
        Stage want = t_.vertex        ? Stage::Vertex
                     : t_.geometry    ? Stage::Geometry
                     : t_.tessControl ? Stage::TessControl
                     : t_.tessEval    ? Stage::TessEval
                                      : Stage::Fragment;
        auto word = [](Stage s) {
            return s == Stage::Vertex        ? "vertex"
                   : s == Stage::Geometry    ? "geometry"
                   : s == Stage::TessControl ? "tessellation control"
                   : s == Stage::TessEval    ? "tessellation evaluation"
                                             : "fragment";
        };
        if (m_.stage() != want)
            error("C3500", {},
                  std::string("a ") + word(m_.stage()) + " program cannot be compiled for a " +
                      word(want) + " profile");
        for (const Instruction* g : m_.globals()) global(g);
        shadowSamplers();
        if (!t_.dynamicSamplerIndexing())
            for (passes::DynamicSamplerIndex& d :
                 passes::analyzeDynamicSamplerIndices(m_, passes::samplerIndexUnrolling()))
                dynamicIndex_.emplace(d.access, std::move(d));
        const Function* entry = m_.entryPoint();
        if (!entry) {
            error("C3500", {}, "the program has no entry point");
            return;
        }
        reach(entry);
    }

private:
    // Samplers read by shadow-compare lookups (passes/shadow_samplers.h): the lookups that
    // will compare, and the samplers that cannot be one GLSL sampler (C3509).
    void shadowSamplers() {
        for (const passes::SamplerGroupReport& r : passes::analyzeShadowSamplers(m_)) {
            std::string name = r.name.empty() ? "a sampler" : "sampler '" + r.name + "'";
            std::string cmp = builtinName(r.compare->builtin());
            if (r.plain) {
                error("C3509", r.plain->loc(),
                      name + " is read both with a shadow comparison (\"" + cmp + "\", line " +
                          std::to_string(r.compare->loc().line) + ") and without one (\"" +
                          builtinName(r.plain->builtin()) +
                          "\"): one GLSL sampler cannot be both; use two samplers");
            } else if (r.aggregate) {
                error("C3509", r.compare->loc(),
                      "shadow comparison (\"" + cmp +
                          "\") of a sampler in a struct or array is not supported");
            } else {
                markCompared(r);
            }
        }
    }
    void markCompared(const passes::SamplerGroupReport& r) {
        for (const Instruction* i : r.lookups) {
            passes::SamplerUse u = passes::builtinSamplerUse(i->builtin(), i->overload());
            if (u == passes::SamplerUse::Compare || u == passes::SamplerUse::Either)
                compared_.insert(i);
        }
    }

    // Cold: the message a caller builds for one then moves out of the hot code with the call.
    [[gnu::cold]] void error(const std::string& code, SourceLoc loc, const std::string& msg) {
        if (seen_.insert(code + msg).second) d_.error(code, loc, msg);
    }
    [[gnu::cold]] void warning(const std::string& code, SourceLoc loc, const std::string& msg) {
        if (seen_.insert(code + msg).second) d_.warning(code, loc, msg);
    }

    std::string versionName() const {
        return t_.es ? "GLSL ES " + std::to_string(t_.version / 100) + "." +
                           std::to_string(t_.version % 100 / 10) + "0"
                     : "GLSL " + std::to_string(t_.version / 100) + "." +
                           std::to_string(t_.version % 100);
    }

    void type(const Type* ty, SourceLoc loc) {
        if (!ty || !checked_.insert(ty)) return;
        switch (ty->kind()) {
        case Type::Kind::Pointer:
            type(ty->element(), loc);
            break;
        case Type::Kind::Array:
            // Before 4.30 arrays of arrays are flattened (ir/passes/flatten_arrays.h), within
            // the limit of a one-dimensional Cg array.
            if (!t_.arraysOfArrays() && becomesArrayOfArrays(ty) && flatLength(ty) > kMaxFlatArray)
                error("C3501", loc,
                      "array " + ty->str() + " flattened for " + versionName() + " has " +
                          std::to_string(flatLength(ty)) + " elements, more than the " +
                          std::to_string(kMaxFlatArray) +
                          " an array may have (arrays of arrays need GLSL 4.30)");
            if (ty->arrayLength() <= 0)
                error("C3501", loc,
                      "unsized array type " + ty->str() + " is not supported in GLSL output");
            type(ty->element(), loc);
            break;
        case Type::Kind::Matrix:
            if (ty->rows() == 1 || ty->cols() == 1)
                error("C3501", loc,
                      "matrix type " + ty->str() +
                          " has a dimension of 1, which GLSL cannot express");
            else if (!isFloatKind(ty->scalarKind()) && ty->scalarKind() != ScalarKind::Bool)
                error("C3501", loc,
                      "GLSL has no " + std::string(scalarKindName(ty->scalarKind())) +
                          " matrices (" + ty->str() + ")");
            // Before 1.20 non-square matrices are arrays of rows
            // (ir/passes/matrices_as_row_arrays.h); global() and reach() refuse the places where
            // arrays cannot go.
            break;
        case Type::Kind::Sampler:
            // Integer samplers are GLSL 1.30 / ES 3.00 types (before: EXT_gpu_shader4, which
            // the glslang cgc validates with does not accept); that comes first.
            if (ty->texelKind() != ScalarKind::Float && !t_.modern()) {
                error("C3501", loc,
                      ty->str() + " needs GLSL 1.30 or GLSL ES 3.00 (target: " + versionName() +
                          ")");
                break;
            }
            switch (ty->samplerDim()) {
            case SamplerDim::Generic:
                error("C3501", loc, "untyped sampler is not supported in GLSL output");
                break;
            case SamplerDim::Dim1D: // ES: a 2D texture of height 1 (ir/passes/sampler1d_as_2d.h)
                break;
            case SamplerDim::Rect:
                if (!t_.samplerRect())
                    error("C3501", loc, ty->str() + " is not available in " + versionName());
                break;
            case SamplerDim::Dim1DArray: // ES 3.00: a sampler2DArray (sampler1d_as_2d.h)
                if (!t_.modern())
                    error("C3501", loc,
                          "sampler1DARRAY needs GLSL 1.30 or GLSL ES 3.00 (target: " +
                              versionName() + ")");
                break;
            case SamplerDim::Dim2DArray:
                if (!t_.modern())
                    error("C3501", loc,
                          "sampler2DARRAY needs GLSL 1.30 or GLSL ES 3.00 (target: " +
                              versionName() + ")");
                break;
            case SamplerDim::CubeArray:
                if (!t_.desktopAtLeast(400))
                    error("C3501", loc,
                          "samplerCUBEARRAY needs GLSL 4.00 (target: " + versionName() + ")");
                break;
            case SamplerDim::Buffer:
                if (!t_.desktopAtLeast(140))
                    error("C3501", loc,
                          "samplerBUF needs GLSL 1.40 (target: " + versionName() + ")");
                break;
            case SamplerDim::Dim2DMS:
            case SamplerDim::Dim2DMSArray:
                if (!t_.desktopAtLeast(150))
                    error("C3501", loc,
                          ty->str() + " needs GLSL 1.50 (target: " + versionName() + ")");
                break;
            default:
                break;
            }
            break;
        case Type::Kind::Struct:
            for (const StructMember& mem : ty->members()) type(mem.type, loc);
            break;
        case Type::Kind::String:
            error("C3501", loc, "string values cannot be expressed in GLSL");
            break;
        default:
            break;
        }
    }

    // True if ty is a non-square matrix the target stores as an array of rows.
    bool rowArray(const Type* ty) const {
        return (passes::isRowArrayMatrix(ty) && !t_.nonSquareMatrices()) ||
               passes::isBoolMatrix(ty);
    }
    bool containsRowArray(const Type* ty) const {
        return (!t_.nonSquareMatrices() && passes::holdsRowArrayMatrix(ty)) ||
               passes::holdsBoolMatrix(ty);
    }
    // An array that FlattenArrays turns into one array (after MatricesAsRowArrays), and the
    // number of elements it then has.
    bool becomesArrayOfArrays(const Type* ty) const {
        const Type* e = ty->element();
        return e->isArray() || rowArray(e);
    }
    long long flatLength(const Type* ty) const {
        long long n = passes::flattenedLength(ty);
        const Type* e = ty;
        while (e->isArray()) e = e->element();
        return rowArray(e) ? n * e->rows() : n;
    }

    // Where code first uses global g (stage variables and entry uniforms carry no location).
    static SourceLoc firstUse(const Block* b, const Instruction* g) {
        for (const Instruction* inst : b->instructions()) {
            for (const Value* op : inst->operands())
                if (op == g && inst->loc().valid()) return inst->loc();
            for (const Block* child : inst->blocks())
                if (SourceLoc l = firstUse(child, g); l.valid()) return l;
        }
        return {};
    }

    void global(const Instruction* g) {
        if (!g->type()->isPointer()) return;
        SourceLoc loc = g->loc();
        for (const Function* f : m_.functions())
            if (!loc.valid()) loc = firstUse(f->body(), g);
        type(g->type(), loc);
        AddressSpace s = g->type()->addressSpace();
        if (s != AddressSpace::Input && s != AddressSpace::Output) return;
        const Type* ty = g->type()->element();
        const Type* e = ty;
        while (e->isArray()) e = e->element();
        // One built-in per row/element (GLSL 1.10/1.20 gl_TexCoord[n], ...): no row arrays
        // or arrays of arrays remain at the interface.
        bool split = splitsIntoFixedSlots(m_, t_, g);
        if (containsRowArray(ty) && !split)
            error("C3501", loc,
                  "stage " + std::string(s == AddressSpace::Input ? "input" : "output") + " '" +
                      g->name() + "' of non-square matrix type " + ty->str() +
                      " needs GLSL 1.20 (target: " + versionName() +
                      ", where such matrices are arrays of rows, which cannot be attributes "
                      "or varyings)");
        if (ty->isArray() && ty->element()->isArray() && !t_.arraysOfArrays() && !split)
            error("C3501", loc,
                  "stage " + std::string(s == AddressSpace::Input ? "input" : "output") + " '" +
                      g->name() + "' is an array of arrays (" + ty->str() +
                      "), which needs GLSL 4.30");
        if (e->isStruct())
            error("C3507", loc,
                  "stage " + std::string(s == AddressSpace::Input ? "input" : "output") + " '" +
                      g->name() + "' of type " + ty->str() +
                      " cannot be a GLSL attribute or varying");
        const std::string& sem = g->interface().semantic;
        if (m_.stage() == Stage::Vertex && s == AddressSpace::Output) {
            bool clipDistance = clipDistanceIndex(sem) >= 0;
            if (clipDistance || sem == "CLPV") {
                if (!ty->isScalar() && !ty->isVector())
                    error("C3501", loc,
                          "clip output '" + g->name() + "' (" + sem + ") must be a " +
                              (clipDistance ? "float" : "float4") + ", not " + ty->str());
                else if (clipDistance ? !t_.clipDistances()
                                      : !t_.clipVertex() && !t_.clipDistances())
                    error("C3501", loc,
                          "output " + sem + " needs user clip " +
                              (clipDistance ? "distances (GLSL 1.30)" : "planes") + ", which " +
                              versionName() + " does not have");
            }
        }
        if (m_.stage() == Stage::Fragment && s == AddressSpace::Output &&
            g->interface().builtin == BuiltinVar::None) {
            auto [base, index] = splitSemanticIndex(g->interface().semantic);
            if (base == "COLOR" && index > 7)
                error("C3506", loc,
                      "fragment output " + g->interface().semantic +
                          ": only COLOR0-COLOR7 are supported");
            else if (base == "COLOR" && index > 0 && !t_.multipleRenderTargets())
                error("C3506", loc,
                      "fragment output " + g->interface().semantic +
                          ": multiple render targets need GLSL ES 3.00 (target: " + versionName() +
                          ")");
        }
    }

    void reach(const Function* f) {
        if (!functions_.insert(f).second) return;
        SourceLoc loc;
        if (!f->body()->instructions().empty()) loc = f->body()->instructions().front()->loc();
        const Type* rt = f->returnType();
        type(rt, loc);
        if (rt->isArray() && !t_.arrayReturn())
            error("C3505", loc,
                  "function '" + f->name() +
                      "' returns an array, which needs GLSL 1.20 or GLSL ES 3.00");
        for (const Param* p : f->params()) {
            type(p->type(), loc);
            copiedValue(p->type(), loc);
        }
        block(f->body());
    }

    void block(const Block* b) {
        for (const Instruction* inst : b->instructions()) {
            instruction(inst);
            for (const Block* child : inst->blocks()) block(child);
        }
    }

    // Before GLSL 1.20 / ES 3.00 arrays cannot be assigned, and the printer copies a value that
    // holds arrays one element per statement (a struct holding arrays member by member): a
    // local S l[4096] of a struct holding a float4[4096] copied is 16 M statements. Such a
    // value is bounded as a flattened array is. Memoised per type.
    uint64_t copyStatements(const Type* ty) {
        if (auto it = copies_.find(ty); it != copies_.end()) return it->second;
        constexpr uint64_t kSaturated = uint64_t(1) << 40;
        uint64_t n = 1;
        if (ty->isArray()) {
            n = std::min(kSaturated,
                         uint64_t(std::max(1, ty->arrayLength())) * copyStatements(ty->element()));
        } else if (ty->isStruct() && typeHolds(ty, [](const Type* x) { return x->isArray(); })) {
            n = 0;
            for (const StructMember& mem : ty->members())
                n = std::min(kSaturated, n + copyStatements(mem.type));
        }
        return copies_[ty] = n;
    }
    void copiedValue(const Type* ty, SourceLoc loc) {
        if (t_.arrayAssignment() || !ty || ty->isPointer()) return;
        if (!ty->isArray() && !ty->isStruct()) return;
        uint64_t n = copyStatements(ty);
        if (n > uint64_t(kMaxFlatArray))
            error("C3501", loc,
                  "a value of type " + ty->str() + " is copied element by element in " +
                      versionName() + " (no array assignment before GLSL 1.20 / ES 3.00), " +
                      std::to_string(n) + " copies, more than the " +
                      std::to_string(kMaxFlatArray) + " an array may have");
    }

    void instruction(const Instruction* inst) {
        SourceLoc loc = inst->loc();
        if (inst->type()) type(inst->type(), loc);
        copiedValue(inst->type(), loc);
        switch (inst->op()) {
        case Op::Builtin: {
            std::string why = builtinUnsupported(t_, *inst, compared_.count(inst) > 0);
            if (!why.empty())
                error("C3004", loc,
                      std::string("function \"") + builtinName(inst->builtin()) +
                          "\" not supported in this profile (" + why + ")");
            else if (std::string w = packEmulationWarning(t_, inst->builtin()); !w.empty())
                warning("C7208", loc, w);
            break;
        }
        case Op::Discard:
            if (!t_.fragment())
                error("C3503", loc,
                      std::string("discard is not allowed in a ") +
                          (t_.geometry      ? "geometry"
                           : t_.tessControl ? "tessellation control"
                           : t_.tessEval    ? "tessellation evaluation"
                                            : "vertex") +
                          " program");
            break;
        case Op::Unary:
            if (inst->unaryOp() == UnaryOp::BitNot && !t_.integerOps())
                error("C3504", loc,
                      "integer bitwise operators need GLSL 1.30 or GLSL ES 3.00 (target: " +
                          versionName() + ")");
            break;
        case Op::Binary:
            if (inst->binaryOp() >= BinaryOp::BitAnd && !t_.integerOps())
                error(
                    "C3504", loc,
                    "integer bitwise and shift operators need GLSL 1.30 or GLSL ES 3.00 (target: " +
                        versionName() + ")");
            break;
        case Op::Call:
            if (inst->callee()) reach(inst->callee());
            break;
        case Op::Access:
            if (auto it = dynamicIndex_.find(inst); it != dynamicIndex_.end()) {
                const passes::DynamicSamplerIndex& d = it->second;
                error("C3510", loc,
                      "array of samplers" + (d.name.empty() ? "" : " '" + d.name + "'") +
                          " indexed by a non-constant expression: " + versionName() +
                          " only allows constant indices into arrays of samplers" +
                          (t_.es ? "" : " (GLSL 4.00 allows dynamically uniform ones)") +
                          passes::dynamicSamplerIndexReason(d, "; "));
            }
            break;
        default:
            break;
        }
    }

    const Module& m_;
    Target t_;
    DiagnosticEngine& d_;
    std::set<std::string> seen_;
    PointerSet<Type> checked_;
    std::unordered_map<const Type*, uint64_t> copies_;
    std::unordered_set<const Function*> functions_;
    PointerSet<Instruction> compared_;
    std::unordered_map<const Instruction*, passes::DynamicSamplerIndex> dynamicIndex_;
};

} // namespace

bool canGenerate(const Module& m, const Target& t, DiagnosticEngine& diags) {
    int before = diags.errorCount();
    Checker(m, t, diags).run();
    checkInterpolationModifiers(m, t, diags);
    return diags.errorCount() == before;
}

bool canGenerate(const Module& m, const Profile& profile, DiagnosticEngine& diags) {
    return canGenerate(m, Target::of(profile), diags);
}

} // namespace cgc::glsl
