// Must not compile with -Werror=unused-result: the configure() result is dropped, and with it
// the only sign that the cascade flies without a configuration.
#include <ladrc/control/ladrc_cascade.hpp>

int main() {
  ladrc::control::LadrcCascade<float> cascade;
#ifdef LADRC_CHECKED
  return cascade.configure({}) ? 0 : 1;
#else
  cascade.configure({});
  return 0;
#endif
}
