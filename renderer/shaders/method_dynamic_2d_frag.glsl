#version 450 core
// Dynamic 2D patterns: the object's accumulated similarity T (pattern → window pixels) is
// inverted per pixel; its scale is folded into one octave and blended between the octaves
// 2^k and 2^(k+1) (weights 1 − f, f) so that the pattern's screen size stays constant.
uniform sampler2D u_tile;
uniform float u_tile_size;
uniform mat3 u_inverse;  // window pixels (GL, y up) → pattern pixels
uniform int u_k;
uniform float u_f;
uniform int u_variance_preserving;
void main() {
  o_surface = surface();
  vec2 u = (u_inverse * vec3(gl_FragCoord.xy, 1.0)).xy / u_tile_size;
  vec4 n0 = texture(u_tile, ldexp(u, ivec2(u_k)));
  vec4 n1 = texture(u_tile, ldexp(u, ivec2(u_k + 1)));
  float w0 = 1.0 - u_f, w1 = u_f;
  vec4 n = w0 * n0 + w1 * n1;
  if (u_variance_preserving != 0) n /= sqrt(w0 * w0 + w1 * w1);
  o_pattern = n;
}
