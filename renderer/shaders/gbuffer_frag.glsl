#version 450 core
in vec3 v_object_position;
in vec3 v_world_normal;
in vec2 v_uv;
in float v_view_depth;
in vec4 v_clip_prev;
in vec4 v_clip_next;

uniform uint u_object_id;
uniform vec3 u_color;
uniform vec3 u_light_direction;
uniform float u_light_intensity;
uniform float u_ambient;
uniform int u_lighting;
uniform vec2 u_viewport;
uniform float u_depth_tolerance;
// The other frames' visibility: (linear depth, object id) per pixel, GL orientation.
uniform sampler2D u_visibility_prev;
uniform sampler2D u_visibility_next;

#ifdef WANT_DEPTH
layout(location = LOC_DEPTH) out float o_depth;
#endif
#ifdef WANT_NORMAL
layout(location = LOC_NORMAL) out vec4 o_normal;
#endif
#ifdef WANT_IDS
layout(location = LOC_IDS) out uvec2 o_ids;
#endif
#ifdef WANT_POSITION
layout(location = LOC_POSITION) out vec4 o_position;
#endif
#ifdef WANT_UV
layout(location = LOC_UV) out vec2 o_uv;
#endif
#ifdef WANT_SHADING
layout(location = LOC_SHADING) out vec4 o_shading;
#endif
#ifdef WANT_MOTION_PREV
layout(location = LOC_MOTION_PREV) out vec4 o_motion_prev;
#endif
#ifdef WANT_MOTION_NEXT
layout(location = LOC_MOTION_NEXT) out vec4 o_motion_next;
#endif

// Image-space motion (x right, y down, pixels) to where this point projects in the other frame,
// and 1 when it is visible there: on screen, in front of the camera, and matching the other
// frame's depth and object in the 2x2 texels around the landing point.
vec4 motion_to(vec4 clip, sampler2D visibility, float slope) {
  if (clip.w <= 0.0) return vec4(0.0);
  vec2 window = (clip.xy / clip.w * 0.5 + 0.5) * u_viewport;
  vec2 d = window - gl_FragCoord.xy;
  vec4 result = vec4(d.x, -d.y, 0.0, 0.0);
  if (any(lessThan(window, vec2(0.0))) || any(greaterThanEqual(window, u_viewport))) return result;
  float expected = clip.w;
  float tolerance = u_depth_tolerance * expected + 1.5 * slope;
  ivec2 base = ivec2(floor(window - 0.5));
  ivec2 limit = ivec2(u_viewport) - 1;
  for (int k = 0; k < 4; ++k) {
    ivec2 texel = clamp(base + ivec2(k & 1, k >> 1), ivec2(0), limit);
    vec2 other = texelFetch(visibility, texel, 0).rg;
    if (uint(other.g + 0.5) == u_object_id && abs(other.r - expected) <= tolerance) {
      result.z = 1.0;
      break;
    }
  }
  return result;
}

void main() {
  vec3 n = normalize(v_world_normal);
  if (!gl_FrontFacing) n = -n;
#ifdef WANT_DEPTH
  o_depth = v_view_depth;
#endif
#ifdef WANT_NORMAL
  o_normal = vec4(n, 0.0);
#endif
#ifdef WANT_IDS
  o_ids = uvec2(u_object_id, uint(gl_PrimitiveID));
#endif
#ifdef WANT_POSITION
  o_position = vec4(v_object_position, 1.0);
#endif
#ifdef WANT_UV
  o_uv = v_uv;
#endif
#ifdef WANT_SHADING
  float diffuse = u_lighting != 0 ? u_ambient + u_light_intensity * max(dot(n, -u_light_direction), 0.0) : 1.0;
  o_shading = vec4(u_color, diffuse);
#endif
  // Derivatives outside the non-uniform branches of motion_to.
  float slope_prev = fwidth(v_clip_prev.w);
  float slope_next = fwidth(v_clip_next.w);
#ifdef WANT_MOTION_PREV
  o_motion_prev = motion_to(v_clip_prev, u_visibility_prev, slope_prev);
#endif
#ifdef WANT_MOTION_NEXT
  o_motion_next = motion_to(v_clip_next, u_visibility_next, slope_next);
#endif
}
