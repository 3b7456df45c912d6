#version 450 core
in float v_view_depth;
uniform uint u_object_id;
layout(location = 0) out vec2 o_visibility;
void main() { o_visibility = vec2(v_view_depth, float(u_object_id)); }
