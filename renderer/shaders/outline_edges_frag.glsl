#version 450 core
// Boundaries between a pixel and its right (bit 0) and upper (bit 1) neighbours: a different
// object (silhouettes, background), a relative jump of linear depth, or a crease of the normals.
uniform sampler2D u_depth;
uniform sampler2D u_normal;
uniform usampler2D u_ids;
uniform float u_depth_threshold;
uniform float u_cos_angle;
layout(location = 0) out uint o_edges;

bool boundary(ivec2 a, ivec2 b) {
  uint ia = texelFetch(u_ids, a, 0).r, ib = texelFetch(u_ids, b, 0).r;
  if (ia != ib) return true;
  if (ia == 0u) return false;
  float da = texelFetch(u_depth, a, 0).r, db = texelFetch(u_depth, b, 0).r;
  if (abs(da - db) > u_depth_threshold * min(da, db)) return true;
  vec3 na = texelFetch(u_normal, a, 0).xyz, nb = texelFetch(u_normal, b, 0).xyz;
  return dot(na, nb) < u_cos_angle;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_ids, 0);
  uint edges = 0u;
  if (p.x + 1 < size.x && boundary(p, p + ivec2(1, 0))) edges |= 1u;
  if (p.y + 1 < size.y && boundary(p, p + ivec2(0, 1))) edges |= 2u;
  o_edges = edges;
}
