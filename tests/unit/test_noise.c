/* test_noise.c - the noise floor (lib/noise.c): the rule at its edge, and
 * that the exact zeros of the paper's car fall below it while its smallest
 * true values stay above (the reasons in modal/noise.h). */
#include <math.h>
#include <stdlib.h>

#include "test_util.h"
#include "modal/frf.h"
#include "modal/noise.h"
#include "modal/road.h"
#include "modal/sim.h"

static void test_rule(void **state)
{
    (void)state;
    assert_true(modal_noise_below(1e-8, 1.0));
    assert_false(modal_noise_below(1.0000001e-8, 1.0));
    assert_true(modal_noise_below(-3e-9, 0.5));
    assert_true(modal_noise_below(0.0, 0.0));
    assert_false(modal_noise_below(NAN, 1.0));
    assert_false(modal_noise_below(INFINITY, 1.0));
    double v[5] = {2.0, -1e-9, NAN, 0.0, -4.0};
    assert_close(modal_noise_scale(v, 5, 1), 4.0, 0);
    assert_close(modal_noise_scale(v, 3, 2), 4.0, 0); /* v[0], v[2], v[4] */
    unsigned char b[5];
    assert_int_equal(modal_noise_floor(v, 5, 1, 4.0, b), 1); /* -1e-9 changes, 0 does not */
    assert_true(!b[0] && b[1] && !b[2] && b[3] && !b[4]);
    assert_int_equal(modal_noise_floor(v, 5, 1, 0.0, NULL), 0);
    double st, sr;
    modal_noise_scales(1.0, 0.1, 2.0, &st, &sr);
    assert_close(st, 1.0, 0);
    assert_close(sr, 0.5, 0);
    modal_noise_scales(0.1, 1.0, 2.0, &st, &sr);
    assert_close(st, 2.0, 0);
    assert_close(sr, 1.0, 0);
}

/* The arm is the largest distance from the centre of mass to an attachment:
 * d2 for the paper's car, a seat's offset when it is the largest. */
static void test_arm(void **state)
{
    (void)state;
    modal_model *m = test_model(NULL);
    assert_close(modal_noise_arm(m), 2.232, 1e-15);
    modal_model_destroy(m);
    const char *sets[] = {"seat.3.longitudinal_offset=3.5", NULL};
    m = test_model(sets);
    assert_close(modal_noise_arm(m), 3.5, 1e-15);
    modal_model_destroy(m);
    assert_close(modal_noise_arm(NULL), 1.0, 0);
}

/* The paper's car under one profile: roll against pitch at every frequency
 * is below the floor; a head against a wheel at 200 Hz is above. */
static void test_paper_frequency_response(void **state)
{
    (void)state;
    modal_model *m = test_model(NULL);
    modal_modes *md = modes_of(m);
    int dofs[4] = {modal_model_dof_index(m, "roll"), modal_model_dof_index(m, "pitch"),
                   modal_model_dof_index(m, "p1_head"), modal_model_dof_index(m, "wheel1")};
    double f[40];
    size_t nf = 0;
    assert_int_equal(modal_frf_grid(MODAL_SPACING_LOG, 0.1, 200.0, 40, f, 40, &nf, NULL), MODAL_OK);
    double complex H[40 * 4];
    modal_frf_ws *ws = modal_frf_ws_create(m->n, 4);
    modal_frf_spec spec = {dofs, 4, MODAL_ROAD_SAME, MODAL_DISP, m->road_delay, NULL};
    assert_int_equal(modal_frf_modal(m, md, &spec, f, nf, H, ws, NULL), MODAL_OK);
    for (size_t k = 0; k < nf; k++) {
        double roll = cabs(H[4 * k]), pitch = cabs(H[4 * k + 1]);
        assert_true(modal_noise_below(roll, pitch));
    }
    double head = cabs(H[4 * (nf - 1) + 2]), wheel = cabs(H[4 * (nf - 1) + 3]);
    assert_false(modal_noise_below(head, wheel));
    modal_frf_ws_destroy(ws);
    modal_modes_destroy(md);
    modal_model_destroy(m);
}

/* The paper's step run: roll's peaks and the final pitch are below the floor
 * of the largest rotational peak; pitch's peaks are not. */
static void test_paper_step_run(void **state)
{
    (void)state;
    modal_model *m = test_model(NULL);
    modal_sim_opts o;
    modal_sim_opts_default(&o);
    modal_sim *s = modal_sim_create(m, &o, NULL);
    int dof[2] = {modal_model_dof_index(m, "pitch"), modal_model_dof_index(m, "roll")};
    assert_int_equal(modal_sim_set_outputs(s, dof, 2, NULL), MODAL_OK);
    modal_road *road = modal_road_create_step(0.3, 0.0, o.speed);
    modal_sim_channel_summary sum[2];
    assert_int_equal(modal_sim_run(s, road, NULL, NULL, sum, 0, NULL), MODAL_OK);
    for (int k = 0; k < 3; k++) {
        double scale = fmax(sum[0].peak[k], sum[1].peak[k]);
        assert_false(modal_noise_below(sum[0].peak[k], scale));
        assert_true(modal_noise_below(sum[1].peak[k], scale));
        assert_true(modal_noise_below(sum[1].final[k], scale));
    }
    assert_true(modal_noise_below(sum[0].final[0], sum[0].peak[0]));
    modal_road_destroy(road);
    modal_sim_destroy(s);
    modal_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rule),
        cmocka_unit_test(test_arm),
        cmocka_unit_test(test_paper_frequency_response),
        cmocka_unit_test(test_paper_step_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
