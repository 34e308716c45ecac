// One triangle that covers the viewport (no vertex buffers: draw 3 vertices with an empty vertex
// array). Fragment shaders read their source with texelFetch(gl_FragCoord.xy), so framebuffer row
// 0 stays image row 0 (the top) end to end.
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(corner * 2.0f - 1.0f, 0.0f, 1.0f);
}
