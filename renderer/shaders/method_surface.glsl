// Shared by the mesh methods' fragment shaders (inserted after #version): the outputs every
// method writes (pattern layers; albedo + diffuse) and the same Lambert + ambient shading as the
// G-buffer's diffuse buffer.
in vec3 v_object_position;
in vec3 v_world_normal;
in vec2 v_uv;
in float v_view_depth;

uniform vec3 u_color;
uniform vec3 u_light_direction;
uniform float u_light_intensity;
uniform float u_ambient;
uniform int u_lighting;

layout(location = 0) out vec4 o_pattern;
layout(location = 1) out vec4 o_surface;

vec4 surface() {
  vec3 n = normalize(v_world_normal);
  if (!gl_FrontFacing) n = -n;
  float diffuse = u_lighting != 0 ? u_ambient + u_light_intensity * max(dot(n, -u_light_direction), 0.0) : 1.0;
  return vec4(u_color, diffuse);
}
