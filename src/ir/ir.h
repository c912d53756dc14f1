// The cgc IR: typed SSA values in structured control flow.
//
// Design (after Tint's core IR and SPIR-V):
// - Every value has a type from the module's TypeTable. Instructions that yield a value
//   are themselves that value (SSA: defined once, never reassigned).
// - Mutable storage is explicit: `Var` instructions yield pointers; Load/Store/Access
//   work through them. Globals (uniforms, stage inputs/outputs, statics) live in the
//   module; locals are Var instructions where the source declared them, so names and
//   scopes survive into readable output.
// - Control flow is structured: If and Loop own their blocks; Break/Continue/Return/
//   Discard are terminators. Cg's && || and ?: evaluate both sides, so there are no
//   phis: values flow across regions through variables.
// - Matrices keep Cg's row meaning (see types.h); Builtin calls name a BuiltinFn from
//   builtins.def, the single description of the Cg standard library.
// - Everything is owned by the Module (arena of nodes); pointers are stable handles.
//
// The verifier (verifier.h) checks these rules; the printer (printer.h) gives the text
// form used by tests and `cgc -ir`.
#pragma once

#include "builtins.h"
#include "types.h"

#include "cgc/diagnostics.h"

#include <memory>
#include <string>
#include <vector>

namespace cgc::ir {

class Block;
class Function;
class Instruction;
class Module;

class Value {
public:
    enum class Kind : uint8_t { Constant, Param, Instruction, Undef };
    Kind valueKind() const { return vkind_; }
    const Type* type() const { return type_; }
    // Source name, if any (variables, parameters, some temporaries). The printer and
    // backends use it as a hint; uniqueness is theirs to ensure.
    const std::string& name() const { return name_; }
    void setName(std::string n) { name_ = std::move(n); }
    int useCount() const { return uses_; }
    // An instruction or a parameter: defined somewhere in the module's code (constants and
    // undefs are not), so a walk over the code meets it there.
    bool hasDefinition() const { return vkind_ == Kind::Instruction || vkind_ == Kind::Param; }
    virtual ~Value() = default;

protected:
    Value(Kind k, const Type* t) : vkind_(k), type_(t) {}

private:
    friend class Module;
    friend class Builder;
    friend class Instruction;
    Kind vkind_;
    const Type* type_;
    std::string name_;
    int uses_ = 0;
};

// A constant of scalar, vector or matrix type. Components in row-major order for
// matrices; each component stored as double: bool 0/1, int an integer in [-2^31, 2^31), uint
// an integer in [0, 2^32) (Module::constant reduces the integer kinds modulo 2^32, so a
// component always holds the exact 32-bit value; constant_fold.h converts and folds).
class Constant : public Value {
public:
    const std::vector<double>& components() const { return components_; }
    bool isSplat() const;
    // Component i of an int/uint/bool constant: its 32-bit pattern, or as a signed int.
    uint32_t bitsAt(size_t i) const;
    int32_t intAt(size_t i) const;

private:
    friend class Module;
    Constant(const Type* t, std::vector<double> c)
        : Value(Kind::Constant, t), components_(std::move(c)) {}
    std::vector<double> components_;
};

// Value of unspecified contents (e.g. reading an unwritten Cg `out` field).
class Undef : public Value {
private:
    friend class Module;
    explicit Undef(const Type* t) : Value(Kind::Undef, t) {}
};

class Param : public Value {
public:
    Function* function() const { return function_; }
    int index() const { return index_; }

private:
    friend class Module;
    Param(const Type* t, Function* f, int i) : Value(Kind::Param, t), function_(f), index_(i) {}
    Function* function_;
    int index_;
};

enum class Op : uint8_t {
    // storage
    Var,          // result: pointer; operands: [initializer]
    Load,         // operands: pointer
    Store,        // operands: pointer, value
    StoreSwizzle, // operands: pointer to vector, value; components(): destination lanes
    Access,       // operands: base (pointer or value), index...; struct indices are constants
    // values
    Swizzle,   // operands: vector or scalar; components(): source lanes
    Construct, // operands: vector: components/subvectors; matrix: row vectors;
               // struct: members; array: elements
    Convert,   // operands: value of the same shape, other scalar kind
    Splat,     // operands: scalar; result vector or matrix
    Unary,     // unaryOp(); operands: value
    Binary,    // binaryOp(); operands: two values of the same shape (componentwise)
    Select,    // operands: cond (bool or bool vector of the result's shape), a, b
    Call,      // callee(); operands: arguments (pointers for out/inout params)
    Builtin,   // builtin(), overload(); operands: arguments
    // control flow
    If,   // operands: cond; blocks: then, else
    Loop, // blocks: init, cond, body, continuing; loopCondition() in cond block
    Break,
    Continue,
    Return, // operands: [value]
    Discard,
    // geometry programs (docs/geometry.md): the stage outputs as written so far become one
    // vertex of the current output primitive / the current strip ends. No operands.
    EmitVertex,
    EndPrimitive,
};

enum class UnaryOp : uint8_t { Negate, LogicalNot, BitNot };
enum class BinaryOp : uint8_t {
    Add,
    Sub,
    Mul,
    Div,
    Mod, // Mul is componentwise, also on matrices (Cg `*`)
    Less,
    LessEqual,
    Greater,
    GreaterEqual,
    Equal,
    NotEqual,
    LogicalAnd,
    LogicalOr, // componentwise, both operands already evaluated
    BitAnd,
    BitOr,
    BitXor,
    Shl,
    Shr,
};

const char* opName(Op op);
const char* unaryOpName(UnaryOp op);
const char* binaryOpName(BinaryOp op);
bool isComparison(BinaryOp op);
bool isTerminator(Op op);

// Stage-interface decorations on a Var in AddressSpace::Input / Output.
enum class BuiltinVar : uint8_t {
    None,
    Position,    // vertex output POSITION/HPOS: clip-space position
    PointSize,   // vertex output PSIZE
    FragCoord,   // fragment input WPOS (and POSITION read in a fragment program)
    FrontFacing, // fragment input FACE
    FragDepth,   // fragment output DEPTH
    // vertex output float[K]: user clip distances (CLP0..CLP5, and CLPV where the target has
    // no clip vertex; passes/clip_distances.h)
    ClipDistance,
    // geometry programs: input PRIMITIVEID / INSTANCEID (gl_PrimitiveIDIn), output PRIMITIVEID
    // (gl_PrimitiveID), output LAYER (gl_Layer), output VIEWPORTINDEX (gl_ViewportIndex)
    PrimitiveId,
    Layer,
    ViewportIndex,
    // tessellation programs (docs/tessellation.md): control input CONTROLPOINT_ID
    // (gl_InvocationID), evaluation input TESSCOORD (gl_TessCoord), and the levels EDGETESS /
    // INNERTESS (gl_TessLevelOuter[4] / gl_TessLevelInner[2]: control output, evaluation input)
    InvocationId,
    TessCoord,
    TessLevelOuter,
    TessLevelInner,
};

// How a varying is interpolated: Cg's semantic modifiers `TEXCOORD0.FLAT`, `.NOPERSPECTIVE`,
// `.CENTROID` (gp4fp.txt); GLSL's flat / noperspective / centroid, SPIR-V's decorations.
enum class Interpolation { Default, Flat, NoPerspective, Centroid };

struct InterfaceInfo {
    std::string semantic; // canonical: POSITION, NORMAL, COLOR0, TEXCOORD3, ATTR5 ...
    BuiltinVar builtin = BuiltinVar::None;
    int location = -1; // vertex inputs, varyings and fragment outputs
    Interpolation interpolation = Interpolation::Default; // varyings only
    // A binding without a semantic (docs/semantics.md, "Automatic allocation"): the Cg path
    // it was allocated for, dotted: a generic vertex attribute is named after its parameter
    // path ("tc", "IN.uv"), a user varying after its member path in the connector struct
    // ("uv", "light.dir"), so the two stages match by it. Empty for semantic bindings.
    std::string userName = {};
    // A name the host chose for the emitted variable (CompileOptions::interfaceNames,
    // passes/name_interface.h); the GLSL backend declares it under exactly this name.
    std::string glslName = {};
    // Tessellation programs: a per-patch variable (PATCHn, the levels), not one per control
    // point (GLSL `patch`, SPIR-V Patch).
    bool patch = false;
};

struct UniformInfo {
    std::string cgName;          // dotted Cg path for reflection
    std::string semantic;        // user semantic on a uniform, if any
    std::string registerBinding; // register(c0) / TEXUNIT2 ...
    int samplerUnit = -1;        // samplers: texture unit from register(sN)/TEXUNITn
    // The uniform's default (`uniform float3 Kd = {0.8, 0.3, 0.2};`, or an entry parameter's
    // `= 32`), evaluated by lowering and flattened in Cg element order: vector components,
    // matrices row by row, arrays element by element, structs member by member; converted to
    // the uniform's scalar kind (bool 0/1, ints exact). Empty: no (constant) default.
    std::vector<double> defaultValue;
    // OpenGL state (`glstate.matrix.mvp`): the Cg path, and the GLSL compatibility built-in
    // holding it in cgc's matrix storage (gl_ModelViewProjectionMatrixTranspose), which GLSL
    // before 1.40 reads instead of declaring a uniform; empty if none (docs/cgfx.md).
    std::string glstate;
    std::string glslBuiltin;
    // As InterfaceInfo::glslName: the host's name for the emitted uniform, used exactly.
    std::string glslName;
};

class Instruction : public Value {
public:
    Op op() const { return op_; }
    Block* parent() const { return parent_; }
    const std::vector<Value*>& operands() const { return operands_; }
    Value* operand(size_t i) const { return operands_.at(i); }
    const std::vector<Block*>& blocks() const { return blocks_; }
    Block* block(size_t i) const { return blocks_.at(i); }

    // Op-specific payload.
    const std::vector<int>& components() const { return components_; } // swizzles
    UnaryOp unaryOp() const { return unary_; }
    BinaryOp binaryOp() const { return binary_; }
    Function* callee() const { return callee_; }
    BuiltinFn builtin() const { return builtin_; }
    int overload() const { return overload_; }
    AddressSpace space() const { return type()->addressSpace(); } // Var
    const InterfaceInfo& interface() const; // Var in Input/Output (empty for anything else)
    const UniformInfo& uniform() const;     // Var in Uniform (empty for anything else)
    Value* loopCondition() const { return loopCond_; } // Loop; null = always
    SourceLoc loc() const { return loc_; }

    bool hasResult() const; // false for Store, control flow, and void calls

private:
    friend class Module;
    friend class Builder;
    Instruction(Op op, const Type* t) : Value(Kind::Instruction, t), op_(op) {}
    Op op_;
    Block* parent_ = nullptr;
    std::vector<Value*> operands_;
    std::vector<Block*> blocks_;
    std::vector<int> components_;
    UnaryOp unary_ = UnaryOp::Negate;
    BinaryOp binary_ = BinaryOp::Add;
    Function* callee_ = nullptr;
    BuiltinFn builtin_ = BuiltinFn::Count;
    int overload_ = -1;
    // Interface and uniform facts belong to global variables: held out of line, so that every
    // other instruction stays small (inline they made each instruction about 600 bytes; a
    // fresh heap page costs a cold compile ~9 us here: docs/performance.md, "Second round").
    struct VarInfo {
        InterfaceInfo interface;
        UniformInfo uniform;
    };
    std::unique_ptr<VarInfo> var_;
    VarInfo& varInfo() {
        if (!var_) var_ = std::make_unique<VarInfo>();
        return *var_;
    }
    Value* loopCond_ = nullptr;
    SourceLoc loc_;
};

class Block {
public:
    const std::vector<Instruction*>& instructions() const { return insts_; }
    Instruction* parentInstruction() const { return parentInst_; } // null: function body
    Function* function() const { return function_; }
    bool endsWithTerminator() const;

private:
    friend class Module;
    friend class Builder;
    std::vector<Instruction*> insts_;
    Instruction* parentInst_ = nullptr;
    Function* function_ = nullptr;
};

enum class ParamDirection : uint8_t { In, Out, InOut }; // Out/InOut params are pointers

class Function {
public:
    const std::string& name() const { return name_; }
    const Type* returnType() const { return returnType_; }
    const std::vector<Param*>& params() const { return params_; }
    ParamDirection paramDirection(size_t i) const { return directions_.at(i); }
    Block* body() const { return body_; }
    bool isEntryPoint() const { return isEntry_; }
    // A helper that spells out a library function (passes/builtin_polyfill.h): its name is the
    // backends' own (`cg_lit`), kept as is, and helpers of one name are overloads.
    bool isLibraryHelper() const { return isLibraryHelper_; }

private:
    friend class Module;
    std::string name_;
    const Type* returnType_ = nullptr;
    std::vector<Param*> params_;
    std::vector<ParamDirection> directions_;
    Block* body_ = nullptr;
    bool isEntry_ = false;
    bool isLibraryHelper_ = false;
};

enum class Stage : uint8_t { Vertex, Fragment, Geometry, TessControl, TessEval };

// A tessellation program's patch (gp5tcp.txt / gp5tep.txt: PATCH_N, the domain, the spacing,
// the order, POINT_MODE; docs/tessellation.md). The control program uses patchVertices (its
// output patch size); the evaluation program all of it.
enum class TessDomain : uint8_t { Triangles, Quads, Isolines };
enum class TessSpacing : uint8_t { Equal, FractionalEven, FractionalOdd };
struct TessellationLayout {
    int patchVertices = 3;
    TessDomain domain = TessDomain::Triangles;
    TessSpacing spacing = TessSpacing::Equal;
    bool clockwise = true; // gp5tep: ORDER_CW is the default
    bool pointMode = false;
};
// The control points every tessellation stage input array holds (gl_MaxPatchVertices).
constexpr int kMaxPatchVertices = 32;
bool isTessellationStage(Stage s);
class Module;
// `stage tess_control patch 3` / `stage tess_eval triangles equal cw patch 3` (cgc -ir).
std::string tessellationStageLine(const Module& m);

// A geometry program's primitives (gp4gp.txt: the entry's primitive modifiers or -po).
enum class InputPrimitive : uint8_t {
    Points,
    Lines,
    LinesAdjacency,
    Triangles,
    TrianglesAdjacency
};
enum class OutputPrimitive : uint8_t { Points, LineStrip, TriangleStrip };
struct GeometryLayout {
    InputPrimitive input = InputPrimitive::Triangles;
    OutputPrimitive output = OutputPrimitive::TriangleStrip;
    int maxVertices = 1;
};
// Vertices per input primitive: 1, 2, 4, 3, 6.
int verticesPerPrimitive(InputPrimitive p);

class Module {
public:
    explicit Module(Stage stage);
    Module(const Module&) = delete;
    Module& operator=(const Module&) = delete;

    Stage stage() const { return stage_; }
    // Geometry programs only: the primitives and the vertex limit.
    const GeometryLayout& geometry() const { return geometry_; }
    void setGeometry(const GeometryLayout& g) { geometry_ = g; }
    // Tessellation programs only: the patch.
    const TessellationLayout& tessellation() const { return tessellation_; }
    void setTessellation(const TessellationLayout& t) { tessellation_ = t; }
    TypeTable& types() { return types_; }
    const TypeTable& types() const { return types_; }

    // Module-scope variables (uniforms, stage interface, statics), in declaration order.
    const std::vector<Instruction*>& globals() const { return globals_; }
    // Functions in definition order; callees before callers is not required.
    const std::vector<Function*>& functions() const { return functions_; }
    // The program's `main`: reads inputs, calls the Cg entry, writes outputs.
    Function* entryPoint() const { return entry_; }
    // Struct types in declaration order (for printing their definitions).
    const std::vector<const Type*>& structs() const { return structs_; }
    void addStruct(const Type* s) { structs_.push_back(s); }

    Function* createFunction(std::string name, const Type* returnType,
                             const std::vector<std::pair<const Type*, ParamDirection>>& params,
                             const std::vector<std::string>& paramNames);
    void setEntryPoint(Function* f);
    void markLibraryHelper(Function* f) { f->isLibraryHelper_ = true; }

    Constant* constant(const Type* t, std::vector<double> components);
    Constant* splatConstant(const Type* t, double v);
    Undef* undef(const Type* t);

    // New global Var (pointer to `type` in `space`); `loc` is its declaration, for diagnostics.
    Instruction* addGlobal(std::string name, const Type* type, AddressSpace space,
                           Value* initializer = nullptr, SourceLoc loc = {});
    InterfaceInfo& interfaceOf(Instruction* var) { return var->varInfo().interface; }
    UniformInfo& uniformOf(Instruction* var) { return var->varInfo().uniform; }

    // Arena allocation used by the Builder.
    Instruction* newInstruction(Op op, const Type* t);
    Block* newBlock(Function* f, Instruction* parent);

    // No operand replacement: passes rebuild functions instead (keeps handles simple).
    void removeGlobal(Instruction* var);
    // Gives a value another type of the same meaning, in place. Only for sampler refinements
    // (passes/shadow_samplers.h: sampler2D -> its depth-compare variant, and pointers to it);
    // the caller keeps loads, stores, calls and parameters consistent.
    void retypeSampler(Value* v, const Type* t) { v->type_ = t; }
    void removeFunction(Function* f);

private:
    Stage stage_;
    GeometryLayout geometry_;
    TessellationLayout tessellation_;
    TypeTable types_;
    std::vector<Instruction*> globals_;
    std::vector<Function*> functions_;
    std::vector<const Type*> structs_;
    Function* entry_ = nullptr;
    std::vector<std::unique_ptr<Value>> values_;
    std::vector<std::unique_ptr<Block>> blocks_;
    std::vector<std::unique_ptr<Function>> functionStorage_;
};

// Appends instructions at the end of a block; checks nothing (the verifier does).
class Builder {
public:
    explicit Builder(Module& m) : m_(m) {}
    Module& module() { return m_; }
    TypeTable& types() { return m_.types(); }

    void setInsertBlock(Block* b) { block_ = b; }
    Block* insertBlock() const { return block_; }
    void setLoc(SourceLoc loc) { loc_ = loc; }
    SourceLoc loc() const { return loc_; }
    // True if the current block already ended (code after return/break is dropped).
    bool blockTerminated() const;

    Instruction* var(std::string name, const Type* type, Value* init = nullptr);
    Value* load(Value* ptr);
    void store(Value* ptr, Value* value);
    void storeSwizzle(Value* ptr, std::vector<int> lanes, Value* value);
    // base: pointer -> pointer result; value -> value result.
    Value* access(Value* base, std::vector<Value*> indices, const Type* elementType);
    Value* swizzle(Value* v, std::vector<int> lanes);
    Value* construct(const Type* t, std::vector<Value*> parts);
    Value* convert(const Type* t, Value* v);
    Value* splat(const Type* t, Value* scalar);
    Value* unary(UnaryOp op, Value* v);
    Value* binary(BinaryOp op, const Type* resultType, Value* a, Value* b);
    Value* select(Value* cond, Value* a, Value* b);
    Value* call(Function* f, std::vector<Value*> args);
    Value* builtin(BuiltinFn fn, int overload, const Type* resultType, std::vector<Value*> args);
    // Creates an If; fills then/else via the returned instruction's blocks.
    Instruction* ifElse(Value* cond);
    Instruction* loop();
    void setLoopCondition(Instruction* loop, Value* cond);
    void breakLoop();
    void continueLoop();
    void ret(Value* v = nullptr);
    void discard();
    void emitVertex();
    void endPrimitive();

    Constant* constInt(int v);
    Constant* constFloat(double v);
    Constant* constBool(bool v);

private:
    Instruction* append(Op op, const Type* t, std::vector<Value*> operands);
    Module& m_;
    Block* block_ = nullptr;
    SourceLoc loc_;
};

} // namespace cgc::ir
