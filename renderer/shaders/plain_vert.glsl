#version 450 core
// The plain baseline: Gouraud shading (Lambert + ambient per vertex), two-sided. The
// model-view-projection is composed in double on the CPU and rounded once.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model_view_projection;
uniform mat3 u_normal_matrix;
uniform vec3 u_light_direction;
uniform float u_light_intensity;
uniform float u_ambient;
uniform int u_lighting;
out float v_front;
out float v_back;
void main() {
  gl_Position = u_model_view_projection * vec4(a_position, 1.0);
  vec3 n = normalize(u_normal_matrix * a_normal);
  float d = dot(n, -u_light_direction);
  v_front = u_lighting != 0 ? u_ambient + u_light_intensity * max(d, 0.0) : 1.0;
  v_back = u_lighting != 0 ? u_ambient + u_light_intensity * max(-d, 0.0) : 1.0;
}
