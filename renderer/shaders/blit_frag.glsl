#version 450 core
// Shows a colour texture in a window (preview), scaled to the window.
uniform sampler2D u_image;
uniform vec2 u_window;
layout(location = 0) out vec4 o_color;
void main() { o_color = texture(u_image, gl_FragCoord.xy / u_window); }
