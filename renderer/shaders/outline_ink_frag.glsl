#version 450 core
// Ink of width u_width pixels centred on the boundaries: coverage falls linearly over one pixel
// at distance u_width / 2 from the nearest boundary segment (antialiased, resolution free).
uniform usampler2D u_edges;
uniform float u_width;
layout(location = 0) out vec4 o_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_edges, 0);
  vec2 centre = vec2(p) + 0.5;
  int r = int(ceil(u_width * 0.5 + 0.5));
  float nearest = 1e9;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      ivec2 q = p + ivec2(dx, dy);
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      uint edges = texelFetch(u_edges, q, 0).r;
      vec2 qc = vec2(q) + 0.5;
      // The boundary with the right neighbour is the segment x = qc.x + 0.5, |y − qc.y| <= 0.5.
      if ((edges & 1u) != 0u) {
        vec2 d = vec2(qc.x + 0.5 - centre.x, max(abs(centre.y - qc.y) - 0.5, 0.0));
        nearest = min(nearest, length(d));
      }
      if ((edges & 2u) != 0u) {
        vec2 d = vec2(max(abs(centre.x - qc.x) - 0.5, 0.0), qc.y + 0.5 - centre.y);
        nearest = min(nearest, length(d));
      }
    }
  float coverage = clamp(u_width * 0.5 - nearest + 0.5, 0.0, 1.0);
  o_color = vec4(0.0, 0.0, 0.0, coverage);
}
