#version 450 core
// Shower door: the 2D pattern fixed in screen space (one tile texel per pixel), masked by the
// objects.
uniform sampler2D u_tile;
uniform float u_tile_size;  // pixels per tile
void main() {
  o_surface = surface();
  o_pattern = textureLod(u_tile, gl_FragCoord.xy / u_tile_size, 0.0);
}
