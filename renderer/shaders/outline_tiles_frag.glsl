#version 450 core
// 1 where an 8x8 tile of the edge image holds any boundary: lets the ink pass skip the
// neighbourhood search far from outlines (most pixels).
uniform usampler2D u_edges;
layout(location = 0) out uint o_any;
void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * 8;
  ivec2 size = textureSize(u_edges, 0);
  uint any_edge = 0u;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      ivec2 q = base + ivec2(x, y);
      if (q.x < size.x && q.y < size.y) any_edge |= texelFetch(u_edges, q, 0).r;
    }
  o_any = any_edge != 0u ? 1u : 0u;
}
