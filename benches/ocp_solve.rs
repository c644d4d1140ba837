//! Criterion benchmarks of the OCP solver: cold solves of committed
//! instances and warm solves of an MPC update (previous solution shifted
//! by 1 s), at N = 50, 150, 300. Run: `cargo bench --bench ocp_solve`.

use criterion::{criterion_group, criterion_main, Criterion};
use ecodrive::ocp::sequence::lead_profile;
use ecodrive::ocp::{shift_for, solve_instance_with, OcpInstance, OcpWorkspace, SolveOptions};
use std::path::Path;

fn load(name: &str) -> OcpInstance {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data/ocp_instances")
        .join(name);
    OcpInstance::from_json(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// Instance of horizon n on the stop-and-go lead, window starting at `s0`.
fn window(template: &OcpInstance, n: usize, s0: usize) -> OcpInstance {
    let (ld, lv) = lead_profile(s0 + n + 2, template.horizon.dt, 13.0);
    let mut i = template.clone();
    i.horizon.n = n;
    i.grade = vec![0.0; n];
    i.position_upper = None;
    i.position_lower = None;
    i.limits.v_max = vec![template.limits.v_max[0]; n + 1];
    i.lead.d = ld[s0..s0 + n + 1].to_vec();
    i.lead.v = lv[s0..s0 + n + 1].to_vec();
    i.initial.d = ld[s0] - 25.0;
    i.initial.v = lv[s0];
    i
}

fn bench(c: &mut Criterion) {
    let template = load("cruise_12.json");
    let opts = SolveOptions::default();
    let mut g = c.benchmark_group("ocp");
    g.sample_size(20);
    for n in [50usize, 150, 300] {
        let inst = window(&template, n, 0);
        let mut ws = OcpWorkspace::default();
        g.bench_function(format!("cold_n{n}"), |b| {
            b.iter(|| solve_instance_with(&mut ws, &inst, &opts, None))
        });
        // warm: the next update (1 s later), from the previous plan shifted
        let first = solve_instance_with(&mut ws, &inst, &opts, None);
        let mut next = window(&template, n, 10);
        let x = first.traj.x[10];
        let u = first.traj.u[9];
        next.initial.d = x[0];
        next.initial.v = x[1];
        next.initial.soc = x[2];
        next.initial.t_front = u[0];
        next.initial.t_rear = u[1];
        let warm = shift_for(&next, &first.primal_dual, 10);
        g.bench_function(format!("warm_n{n}"), |b| {
            b.iter(|| solve_instance_with(&mut ws, &next, &opts, Some(&warm)))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
