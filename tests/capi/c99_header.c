/* Compiled with -std=c99 -Wall -Wextra -Werror -pedantic: the header is
 * C99-clean. Runs a minimal load-update-free cycle so it links too. */
#include <fdcc/fdcc.h>

#include <stdio.h>

int main(void) {
  fdcc_params params = fdcc_params_default();
  fdcc_model *model = NULL;
  fdcc_status s;
  const char *urdf =
      "<robot name=\"r\"><link name=\"base_link\"/>"
      "<joint name=\"j\" type=\"continuous\"><parent link=\"base_link\"/><child link=\"tip\"/>"
      "<axis xyz=\"0 0 1\"/></joint><link name=\"tip\"/></robot>";
  s = fdcc_model_from_urdf(urdf, "base_link", "tip", &model);
  if (s != FDCC_OK) {
    printf("error %d: %s\n", (int)s, fdcc_last_error());
    return 1;
  }
  {
    fdcc_controller *ctrl = NULL;
    double q[1] = {0.1};
    fdcc_wrench w = {{0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}};
    size_t dof = 0;
    s = fdcc_controller_new(model, "tip", "tip", &params, &ctrl);
    if (s == FDCC_OK) s = fdcc_controller_dof(ctrl, &dof);
    if (s == FDCC_OK) s = fdcc_controller_update(ctrl, q, dof, &w, 0.01, q, NULL);
    fdcc_controller_free(ctrl);
  }
  fdcc_model_free(model);
  printf("c99 %s\n", s == FDCC_OK ? "ok" : fdcc_last_error());
  return s == FDCC_OK ? 0 : 1;
}
