#version 450 core
// The stylization methods that draw the meshes again. The model-view matrix is composed in
// double precision on the CPU, so objects far from the origin keep their precision.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;

out vec3 v_object_position;
out vec3 v_world_normal;
out vec2 v_uv;
out float v_view_depth;

void main() {
  vec4 view = u_model_view * vec4(a_position, 1.0);
  gl_Position = u_projection * view;
  v_object_position = a_position;
  v_world_normal = u_normal_matrix * a_normal;
  v_uv = a_uv;
  v_view_depth = -view.z;
}
