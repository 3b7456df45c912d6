#version 450 core
// The methods computed on the CPU (NPR Gabor splatting, advection): their pattern layers and the
// G-buffer's albedo and diffuse become the method's pattern and surface.
uniform sampler2D u_cpu_pattern;  // GL orientation, RGBA layers
uniform sampler2D u_shading;      // albedo rgb, diffuse a
uniform usampler2D u_ids;         // object id, triangle id
layout(location = 0) out vec4 o_pattern;
layout(location = 1) out vec4 o_surface;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  if (texelFetch(u_ids, p, 0).r == 0u) {
    o_pattern = vec4(0.0);
    o_surface = vec4(0.0, 0.0, 0.0, -1.0);
    return;
  }
  o_pattern = texelFetch(u_cpu_pattern, p, 0);
  o_surface = texelFetch(u_shading, p, 0);
}
