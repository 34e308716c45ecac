// Deliberately broken: tests/gl/shader_test.cpp checks that the compile error names this file
// and line 5.
float brokenHelper() {
    float x = 1.0;
    return x + undefinedIdentifier;
}
