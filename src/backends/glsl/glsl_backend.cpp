// GLSL backend: Print (the file), and generate() = Raise then Print (see glsl_backend.h).
//
// Design: print() runs on the raised module (raise.cpp). It names everything at module
// scope (glsl_interface.cpp for the stage interface; uniforms and statics keep their Cg
// names unless GLSL reserves them, see glsl_names.h), prints the functions reachable from the entry
// point callees first (printer.h; the entry point is `void main()`), and assembles the file:
//
//   #version N [es]
//   #extension ... : require        (those the printed code asked for)
//   precision ...;                  (ES: highp, or mediump on ES 1.00 fragment shaders
//                                    without GL_FRAGMENT_PRECISION_HIGH)
//   struct definitions              (used ones, dependencies first)
//   uniforms, stage inputs, stage outputs, statics
//   cg_* helper functions           (only those used)
//   functions
//
// GlslOutput::globalNames maps every global to its name in the code (e.g.
// "gl_TexCoord[0]"); generate() adds the variables the passes replaced, which stay valid
// handles, by the name of their successor (RaisedModule::replacedGlobals).
#include "base/pointer_set.h"

#include "geometry_interface.h"
#include "glsl_backend.h"
#include "tessellation_interface.h"

#include "glsl_emit.h"
#include "glsl_interface.h"
#include "glsl_names.h"
#include "printer.h"

#include <algorithm>
#include <functional>
#include <unordered_set>

namespace cgc::glsl {

using namespace cgc::ir;

namespace {

void collectCallees(const Block* b, std::vector<const Function*>& out) {
    for (const Instruction* inst : b->instructions()) {
        if (inst->op() == Op::Call && inst->callee()) out.push_back(inst->callee());
        for (const Block* child : inst->blocks()) collectCallees(child, out);
    }
}

// Functions reachable from the entry point, callees before callers.
std::vector<const Function*> printOrder(const Module& m) {
    std::vector<const Function*> order;
    std::unordered_set<const Function*> seen;
    std::function<void(const Function*)> visit = [&](const Function* f) {
        if (!seen.insert(f).second) return;
        std::vector<const Function*> callees;
        collectCallees(f->body(), callees);
        for (const Function* c : callees) visit(c);
        order.push_back(f);
    };
    if (m.entryPoint()) visit(m.entryPoint());
    return order;
}

void collectTypes(const Type* t, std::vector<const Type*>& structs, PointerSet<Type>& seen) {
    if (!t || !seen.insert(t)) return;
    if (t->isPointer() || t->isArray()) collectTypes(t->element(), structs, seen);
    if (t->isStruct()) {
        for (const StructMember& m : t->members()) collectTypes(m.type, structs, seen);
        structs.push_back(t); // after its members' struct types
    }
}

void collectBlockTypes(const Block* b, std::vector<const Type*>& structs, PointerSet<Type>& seen) {
    for (const Instruction* inst : b->instructions()) {
        collectTypes(inst->type(), structs, seen);
        // Instructions and parameters are collected where they are defined, which comes
        // first (globals, then program order): only constants and undefs are new here.
        for (const Value* op : inst->operands())
            if (!op->hasDefinition()) collectTypes(op->type(), structs, seen);
        for (const Block* child : inst->blocks()) collectBlockTypes(child, structs, seen);
    }
}

std::string precisionBlock(const Target& t, const std::set<std::string>& samplers) {
    if (!t.es) return "";
    std::vector<std::string> types{"float", "int"};
    // ES sampler types that may carry a precision (sampler3D, the shadow/array ones and the
    // integer ones have no default in fragment shaders), in a fixed order.
    for (const char* s : {"sampler2D", "samplerCube", "sampler3D", "sampler2DShadow",
                          "samplerCubeShadow", "sampler2DArray", "sampler2DArrayShadow"})
        if (samplers.count(s)) types.push_back(s);
    for (const char* prefix : {"i", "u"})
        for (const char* s : {"sampler2D", "samplerCube", "sampler3D", "sampler2DArray"})
            if (samplers.count(prefix + std::string(s))) types.push_back(prefix + std::string(s));
    auto lines = [&](const char* q) {
        std::string s;
        for (const std::string& ty : types) s += std::string("precision ") + q + " " + ty + ";\n";
        return s;
    };
    if (t.version < 300 && t.fragment())
        return "#ifdef GL_FRAGMENT_PRECISION_HIGH\n" + lines("highp") + "#else\n" +
               lines("mediump") + "#endif\n";
    return lines("highp");
}

} // namespace

std::vector<std::string> emittedMemberNames(const std::vector<std::string>& cgNames) {
    return structMemberNames(cgNames);
}

GlslOutput print(Module& m, const Target& t) {
    // ---- Names
    EmitContext ctx(m, t);
    // Names a host asked for (passes/name_interface.h) are taken first, exactly.
    for (const Instruction* g : m.globals()) {
        const std::string& wanted = g->type()->addressSpace() == AddressSpace::Uniform
                                        ? g->uniform().glslName
                                        : g->interface().glslName;
        if (!wanted.empty()) ctx.names.reserve(wanted);
    }
    std::vector<std::string> interfaceDecls = planInterface(ctx);
    std::vector<const Function*> order = printOrder(m);
    // Library helpers (passes/builtin_polyfill.h) first, with the printer's own cg_* helpers:
    // they call no user function.
    std::stable_partition(order.begin(), order.end(),
                          [](const Function* f) { return f->isLibraryHelper(); });

    std::vector<const Type*> structs;
    PointerSet<Type> seenTypes;
    for (const Instruction* g : m.globals()) collectTypes(g->type(), structs, seenTypes);
    for (const Function* f : order) {
        collectTypes(f->returnType(), structs, seenTypes);
        for (const Param* p : f->params()) collectTypes(p->type(), structs, seenTypes);
        collectBlockTypes(f->body(), structs, seenTypes);
    }
    // Declaration order of the module where it is known (dependencies still first).
    std::vector<const Type*> structOrder;
    {
        PointerSet<Type> used;
        for (const Type* s : structs) used.insert(s);
        PointerSet<Type> placed;
        std::function<void(const Type*)> place = [&](const Type* s) {
            if (!used.count(s) || !placed.insert(s)) return;
            for (const StructMember& mem : s->members()) {
                const Type* e = mem.type;
                while (e->isArray()) e = e->element();
                if (e->isStruct()) place(e);
            }
            structOrder.push_back(s);
        };
        for (const Type* s : m.structs()) place(s);
        for (const Type* s : structs) place(s);
    }
    for (const Type* s : structOrder) ctx.structNameOf(s);

    for (const Instruction* g : m.globals()) {
        AddressSpace s = g->type()->addressSpace();
        if (s == AddressSpace::Uniform && !g->uniform().glslBuiltin.empty() && !t.es &&
            t.version < 140)
            ctx.globalName[g] = g->uniform().glslBuiltin; // OpenGL state: the built-in
        else if (s == AddressSpace::Uniform && !g->uniform().glslName.empty())
            ctx.globalName[g] = g->uniform().glslName;
        else if (s == AddressSpace::Uniform || s == AddressSpace::Private)
            ctx.globalName[g] = ctx.names.claim(g->name(), "g");
    }
    // Function names in definition order (so the first of two overloads keeps the name).
    // Library helpers (passes/builtin_polyfill.h) keep theirs, in this backend's own cg_
    // namespace, as GLSL overloads.
    std::unordered_set<const Function*> printed(order.begin(), order.end());
    for (const Function* f : m.functions())
        if (printed.count(f))
            ctx.functionName[f] = f->isEntryPoint()      ? "main"
                                  : f->isLibraryHelper() ? f->name()
                                                         : ctx.names.claim(f->name(), "f");

    // ---- Print
    std::vector<std::string> functionTexts;
    for (const Function* f : order) functionTexts.push_back(FunctionPrinter(ctx, *f).print());

    std::vector<std::string> uniforms, statics;
    for (const Instruction* g : m.globals()) {
        AddressSpace s = g->type()->addressSpace();
        const Type* ty = g->type()->element();
        const std::string& name = ctx.globalName[g];
        const Value* init = g->operands().empty() ? nullptr : g->operand(0);
        std::string initText;
        if (init && init->valueKind() == Value::Kind::Constant)
            initText = " = " + ctx.constant(static_cast<const Constant*>(init)).text;
        if (s == AddressSpace::Uniform && name == g->uniform().glslBuiltin) {
            continue; // a compatibility built-in: declared by GLSL
        } else if (s == AddressSpace::Uniform) {
            std::string q = "uniform ";
            // A texture unit (sema/sampler_units.h); an array's elements take N, N + 1 ...
            if (g->uniform().samplerUnit >= 0 && t.samplerBindings())
                q = "layout(binding = " + std::to_string(g->uniform().samplerUnit) + ") uniform ";
            uniforms.push_back(q + ctx.declare(ty, name) +
                               (t.uniformInitializers() ? initText : "") + ";");
        } else if (s == AddressSpace::Private) {
            statics.push_back(ctx.declare(ty, name) + initText + ";");
        }
    }
    std::string structText;
    for (const Type* s : structOrder) {
        structText += "struct " + ctx.structNameOf(s) + " {\n";
        for (size_t i = 0; i < s->members().size(); ++i)
            structText += "    " + ctx.declare(s->members()[i].type, ctx.memberName(s, i)) + ";\n";
        if (s->members().empty()) // GLSL has no empty structs (Cg: a struct with only methods)
            structText += "    bool cg_empty;\n";
        structText += "};\n\n";
    }

    // ---- Assemble
    std::string out =
        "#version " + std::to_string(t.version) + (t.es && t.version >= 300 ? " es" : "") + "\n";
    for (const auto& [name, required] : ctx.extensions)
        out += "#extension " + name + (required ? " : require\n" : " : enable\n");
    out += precisionBlock(t, ctx.samplersUsed);
    out += "\n";
    if (m.stage() == Stage::Geometry) out += geometryLayoutLines(m) + "\n";
    if (isTessellationStage(m.stage())) out += tessellationLayoutLines(m) + "\n";
    out += structText;
    bool any = false;
    for (const auto* group : {&uniforms, &interfaceDecls, &statics}) {
        for (const std::string& l : *group) out += l + "\n";
        any = any || !group->empty();
    }
    if (any) out += "\n";
    out += ctx.helpers.text();
    for (size_t i = 0; i < functionTexts.size(); ++i) out += (i ? "\n" : "") + functionTexts[i];

    GlslOutput result;
    result.code = std::move(out);
    for (const Instruction* g : m.globals()) result.globalNames[g] = ctx.globalName[g];
    return result;
}

GlslOutput generate(Module& m, const Target& t) {
    RaisedModule raised = raise(m, t);
    GlslOutput result = print(m, t);
    result.cgTypes = std::move(raised.cgTypes);
    for (const auto& [old, now] : raised.replacedGlobals) {
        auto it = result.globalNames.find(now);
        result.globalNames[old] = it != result.globalNames.end() ? it->second : std::string();
    }
    return result;
}

GlslOutput generate(Module& m, const Profile& profile) {
    return generate(m, Target::of(profile));
}

} // namespace cgc::glsl
