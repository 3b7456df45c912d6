#version 450 core
// Linear depth and object id of another frame (t ± 1/fps), for the motion-vector masks.
layout(location = 0) in vec3 a_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
out float v_view_depth;
void main() {
  vec4 view = u_model_view * vec4(a_position, 1.0);
  gl_Position = u_projection * view;
  v_view_depth = -view.z;
}
