// Shared by the ir_verifier*_test.cpp files: the fixtures (VerifierTest and its fragment
// variant, one class for every file) and `Surgery` (per file, in an anonymous namespace).
//
// The Builder checks nothing, so most broken IR is built with it directly. Breakage
// that the Builder cannot produce (null operands, wrong parent links, a wrong result
// type) is made through `Surgery` below, which reaches the private members with the
// standard explicit-instantiation access rule instead of editing the headers.
#pragma once

#include "ir/ir.h"
#include "ir/printer.h"
#include "ir/verifier.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cgc::ir {
namespace {

// ---------------------------------------------------------------- private access

// Access checks do not apply to the template arguments of an explicit instantiation,
// so Rob<Tag, &X::member> may name a private member; get(Tag) hands the pointer out.
template <typename Tag, typename Tag::type M> struct Rob {
    friend typename Tag::type get(Tag) { return M; }
};
#define CGC_ROB(TagName, Class, MemberType, member)                                                \
    struct TagName {                                                                               \
        using type = MemberType Class::*;                                                          \
        friend type get(TagName);                                                                  \
    };                                                                                             \
    template struct Rob<TagName, &Class::member>

CGC_ROB(InstParent, Instruction, Block*, parent_);
CGC_ROB(InstOperands, Instruction, std::vector<Value*>, operands_);
CGC_ROB(InstBlocks, Instruction, std::vector<Block*>, blocks_);
CGC_ROB(ValueType, Value, const Type*, type_);
CGC_ROB(BlockInsts, Block, std::vector<Instruction*>, insts_);
CGC_ROB(BlockParent, Block, Instruction*, parentInst_);
CGC_ROB(ModuleGlobals, Module, std::vector<Instruction*>, globals_);
#undef CGC_ROB

struct Surgery {
    static void setParent(Instruction* i, Block* b) { i->*get(InstParent{}) = b; }
    static std::vector<Value*>& operands(Instruction* i) { return i->*get(InstOperands{}); }
    static std::vector<Block*>& blocks(Instruction* i) { return i->*get(InstBlocks{}); }
    static void setType(Value* v, const Type* t) { v->*get(ValueType{}) = t; }
    static std::vector<Instruction*>& insts(Block* b) { return b->*get(BlockInsts{}); }
    static void setParentInstruction(Block* b, Instruction* i) { b->*get(BlockParent{}) = i; }
    static std::vector<Instruction*>& globals(Module& m) { return m.*get(ModuleGlobals{}); }
};

// ---------------------------------------------------------------- fixture

using SK = ScalarKind;

} // namespace

// Outside the anonymous namespace: gtest requires one fixture class per suite across the
// files that share it.
class VerifierTest : public ::testing::Test {
protected:
    explicit VerifierTest(Stage stage = Stage::Vertex) : m(stage), T(m.types()), b(m) {
        f1 = T.floatType();
        f2 = T.vector(SK::Float, 2);
        f3 = T.vector(SK::Float, 3);
        f4 = T.vector(SK::Float, 4);
        f4x4 = T.matrix(SK::Float, 4, 4);
        i1 = T.intType();
        b1 = T.boolType();
        voidT = T.voidType();
        main = m.createFunction("main", voidT, {}, {});
        m.setEntryPoint(main);
        b.setInsertBlock(main->body());
    }

    ::testing::AssertionResult isValid() {
        std::vector<std::string> errors = verifyModule(m);
        if (errors.empty()) return ::testing::AssertionSuccess();
        auto r = ::testing::AssertionFailure() << "unexpected messages:\n";
        for (const std::string& e : errors) r << "  " << e << "\n";
        return r << printModule(m);
    }

    ::testing::AssertionResult hasError(const std::string& phrase) {
        std::vector<std::string> errors = verifyModule(m);
        for (const std::string& e : errors)
            if (e.find(phrase) != std::string::npos) return ::testing::AssertionSuccess();
        auto r = ::testing::AssertionFailure()
                 << "no message contains \"" << phrase << "\"; got:\n";
        for (const std::string& e : errors) r << "  " << e << "\n";
        return r << printModule(m);
    }

    Instruction* local(const std::string& name, const Type* t) { return b.var(name, t); }
    Function* func(const std::string& name, const Type* ret,
                   std::vector<std::pair<const Type*, ParamDirection>> params = {},
                   std::vector<std::string> names = {}) {
        return m.createFunction(name, ret, params, names);
    }
    const Type* fptr(const Type* t) { return T.pointer(t, AddressSpace::Function); }

    Module m;
    TypeTable& T;
    Builder b;
    const Type *f1, *f2, *f3, *f4, *f4x4, *i1, *b1, *voidT;
    Function* main;
};

class FragmentVerifierTest : public VerifierTest {
protected:
    FragmentVerifierTest() : VerifierTest(Stage::Fragment) {}
};

} // namespace cgc::ir
