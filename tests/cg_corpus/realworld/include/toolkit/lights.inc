// Light interface shared by toolkit_interfaces.cg and toolkit_projector.cg (Cg Toolkit
// "interfaces" sample style): one interface, several implementing structs with data
// members and member functions. Guarded with #ifndef rather than #pragma once.
#ifndef TOOLKIT_LIGHTS_INC
#define TOOLKIT_LIGHTS_INC

interface Light
{
    // returns the light's colour at P and the unit vector towards the light in L
    float3 illuminate(float3 P, out float3 L);
};

struct DirectionalLight : Light
{
    float3 direction;
    float3 color;
    float3 illuminate(float3 P, out float3 L)
    {
        L = -normalize(direction);
        return color;
    }
};

struct PointLight : Light
{
    float3 position;
    float3 color;
    float3 attenuation;    // constant, linear, quadratic
    float3 illuminate(float3 P, out float3 L)
    {
        float3 d = position - P;
        float dist = length(d);
        L = d / dist;
        return color / dot(attenuation, float3(1.0, dist, dist * dist));
    }
};

struct SpotLight : Light
{
    float3 position;
    float3 direction;
    float3 color;
    float2 cosCone;        // cos(inner), cos(outer)
    float3 illuminate(float3 P, out float3 L)
    {
        L = normalize(position - P);
        float c = dot(-L, normalize(direction));
        return color * smoothstep(cosCone.y, cosCone.x, c);
    }
};

#endif
