#version 450 core
// Texture mapping: the 2D pattern through the mesh uvs, trilinear mipmapping; its screen size
// follows perspective.
uniform sampler2D u_tile;
uniform float u_uv_scale;  // tiles per uv unit
void main() {
  o_surface = surface();
  o_pattern = texture(u_tile, v_uv * u_uv_scale);
}
