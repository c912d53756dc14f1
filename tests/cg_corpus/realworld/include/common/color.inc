// Colour helpers shared through include/compat.inc (a two-level include chain).
#pragma once

static const float3 kLumaWeights = float3(0.299, 0.587, 0.114);

float luma(float3 c) { return dot(c, kLumaWeights); }

float3 toLinear(float3 c, float gamma) { return pow(max(c, 0.0), float3(gamma, gamma, gamma)); }
float3 toGamma(float3 c, float gamma) { return pow(max(c, 0.0), float3(1.0 / gamma, 1.0 / gamma, 1.0 / gamma)); }
