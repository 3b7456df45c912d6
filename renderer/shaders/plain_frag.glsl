#version 450 core
in float v_front;
in float v_back;
uniform vec3 u_color;
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(u_color * (gl_FrontFacing ? v_front : v_back), 1.0); }
