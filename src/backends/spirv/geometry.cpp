// SPIR-V geometry entry points (spirvg; docs/geometry.md).
//
// Why a file of its own: the execution modes are the only part of a geometry module the rest
// of the writer does not share with the vertex and fragment stages (the stage variables are
// ordinary Input/Output variables, POSITION and PSIZE inputs arrays decorated BuiltIn, and
// emit_vertex / end_primitive are OpEmitVertex / OpEndPrimitive in spirv_function.cpp).
#include "spirv_internal.h"

namespace cgc::spirv {

using namespace cgc::ir;

void emitGeometryExecutionModes(Words& out, const Module& m, uint32_t entry) {
    const GeometryLayout& g = m.geometry();
    spv::ExecutionMode input = spv::ExecutionModeTriangles;
    switch (g.input) {
    case InputPrimitive::Points:
        input = spv::ExecutionModeInputPoints;
        break;
    case InputPrimitive::Lines:
        input = spv::ExecutionModeInputLines;
        break;
    case InputPrimitive::LinesAdjacency:
        input = spv::ExecutionModeInputLinesAdjacency;
        break;
    case InputPrimitive::Triangles:
        input = spv::ExecutionModeTriangles;
        break;
    case InputPrimitive::TrianglesAdjacency:
        input = spv::ExecutionModeInputTrianglesAdjacency;
        break;
    }
    spv::ExecutionMode output = spv::ExecutionModeOutputTriangleStrip;
    switch (g.output) {
    case OutputPrimitive::Points:
        output = spv::ExecutionModeOutputPoints;
        break;
    case OutputPrimitive::LineStrip:
        output = spv::ExecutionModeOutputLineStrip;
        break;
    case OutputPrimitive::TriangleStrip:
        output = spv::ExecutionModeOutputTriangleStrip;
        break;
    }
    emitOp(out, spv::OpExecutionMode, {entry, uint32_t(input)});
    emitOp(out, spv::OpExecutionMode, {entry, spv::ExecutionModeInvocations, 1u});
    emitOp(out, spv::OpExecutionMode, {entry, uint32_t(output)});
    emitOp(out, spv::OpExecutionMode,
           {entry, spv::ExecutionModeOutputVertices, uint32_t(g.maxVertices)});
}

} // namespace cgc::spirv
