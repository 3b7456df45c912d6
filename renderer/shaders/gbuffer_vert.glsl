#version 450 core
// G-buffer: one vertex program for every buffer set; the fragment program's outputs depend on
// the WANT_* defines. Motion: the same object-space point through the previous and next
// frames' model-view-projection; clip coordinates are affine in the object position, so their
// perspective-correct interpolation is exact at every fragment. Every matrix is composed in
// double precision on the CPU and rounded once (relative to the eye), so objects and cameras far
// from the origin keep their precision.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
uniform mat4 u_prev_mvp;
uniform mat4 u_next_mvp;

out vec3 v_object_position;
out vec3 v_world_normal;
out vec2 v_uv;
out float v_view_depth;
out vec4 v_clip_prev;
out vec4 v_clip_next;

void main() {
  vec4 view = u_model_view * vec4(a_position, 1.0);
  gl_Position = u_projection * view;
  v_object_position = a_position;
  v_world_normal = u_normal_matrix * a_normal;
  v_uv = a_uv;
  v_view_depth = -view.z;
  v_clip_prev = u_prev_mvp * vec4(a_position, 1.0);
  v_clip_next = u_next_mvp * vec4(a_position, 1.0);
}
