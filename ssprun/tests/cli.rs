//! The command line against our SSP and against copies of it broken on purpose.

mod common;

use common::{edit, edit_in_zip, ssp_path, ssprun, stderr, stdout, unpack};

fn csv(path: &std::path::Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn check_finds_nothing_in_our_ssp() {
    let out = ssprun(&["check", ssp_path().to_str().unwrap()]);
    assert!(out.status.success(), "{}{}", stdout(&out), stderr(&out));
    assert!(stdout(&out).ends_with("no findings\n"), "{}", stdout(&out));
}

#[test]
fn check_reports_each_defect_on_one_line_naming_component_and_variable() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = unpack(dir.path());
    // A connection between different units, one into an output, one into an Enumeration
    // parameter, a binding to a variable the plant lacks, and an FMU whose model
    // description carries a GUID its binary does not know.
    edit(
        &ssd,
        r#"startConnector="phi_ref" endElement="controller""#,
        r#"startConnector="phi_ref_d1" endElement="controller""#,
    );
    edit(
        &ssd,
        "</ssd:Connections>",
        r#"<ssd:Connection startElement="controller" startConnector="u_y" endElement="reference" endConnector="theta_ref"/>
        <ssd:Connection startElement="reference" startConnector="psi_ref" endElement="controller" endConnector="mode"/>
        </ssd:Connections>"#,
    );
    edit(
        &dir.path().join("resources/plant.ssv"),
        "</ssv:Parameters>",
        r#"<ssv:Parameter name="d_tau_w"><ssv:Real value="1.0"/></ssv:Parameter></ssv:Parameters>"#,
    );
    edit_in_zip(
        &dir.path().join("resources/AttitudeReference.fmu"),
        "modelDescription.xml",
        |md| md.replacen("guid=\"{", "guid=\"{0", 1),
    );

    let out = ssprun(&["check", ssd.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}{}",
        stdout(&out),
        stderr(&out)
    );
    let text = stdout(&out);
    let expected = [
        "controller.phi_ref: connection reference.phi_ref_d1 -> controller.phi_ref joins unit rad/s to unit rad",
        "reference.theta_ref: connection controller.u_y -> reference.theta_ref ends at causality output, not input",
        "reference.theta_ref: connection controller.u_y -> reference.theta_ref joins unit N.m to unit rad",
        "controller.mode: connection reference.psi_ref -> controller.mode ends at causality parameter, not input",
        "controller.mode: connection reference.psi_ref -> controller.mode joins type Real to type Enumeration",
        "controller.mode: connection reference.psi_ref -> controller.mode joins unit rad to unit (none)",
        "plant.d_tau_w: bound by resources/plant.ssv, but plant's FMU QuadrotorAttitudePlant has no such variable",
        "reference: fmi2Instantiate refused the GUID {0",
    ];
    for line in expected {
        assert!(
            text.lines().any(|l| l.starts_with(line)),
            "missing {line:?} in\n{text}"
        );
    }
    let guid_line = text.lines().find(|l| l.starts_with("reference:")).unwrap();
    assert!(
        guid_line.to_lowercase().contains("guid"),
        "the FMU's own message is missing: {guid_line}"
    );
    assert_eq!(text.lines().count(), expected.len(), "{text}");
}

#[test]
fn run_refuses_a_binding_to_a_missing_variable_before_it_starts() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = unpack(dir.path());
    edit(
        &dir.path().join("resources/controller.ssv"),
        "</ssv:Parameters>",
        r#"<ssv:Parameter name="roll.k4"><ssv:Real value="1.0"/></ssv:Parameter></ssv:Parameters>"#,
    );
    let csv_path = dir.path().join("out.csv");
    let out = ssprun(&[
        "run",
        ssd.to_str().unwrap(),
        "--stop",
        "0.01",
        "--output",
        csv_path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("controller.roll.k4: bound by resources/controller.ssv, but controller's FMU HosmdoAttitudeController has no such variable"),
        "{}",
        stderr(&out)
    );
    assert!(!csv_path.exists(), "the run started");

    let out = ssprun(&["run", ssd.to_str().unwrap(), "--set", "plant.omega_w_0=1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains(
            "plant.omega_w_0: plant's FMU QuadrotorAttitudePlant has no variable \"omega_w_0\""
        ),
        "{}",
        stderr(&out)
    );
}

#[test]
fn gauss_seidel_refuses_an_algebraic_loop_and_names_it_jacobi_runs_it() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = unpack(dir.path());
    // The controller's u_x feeds its own phi input: u depends directly on phi.
    edit(
        &ssd,
        r#"startElement="plant" startConnector="phi" endElement="controller" endConnector="phi""#,
        r#"startElement="controller" startConnector="u_x" endElement="controller" endConnector="phi""#,
    );
    let path = ssd.to_str().unwrap();
    let out = ssprun(&["run", path, "--stop", "0.01"]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("algebraic loop: controller.phi -> controller.u_x -> controller.phi"),
        "{}",
        stderr(&out)
    );
    let out = ssprun(&["check", path]);
    assert!(
        stdout(&out).contains("algebraic loop controller.phi -> controller.u_x -> controller.phi"),
        "{}",
        stdout(&out)
    );
    let out = ssprun(&[
        "run",
        path,
        "--stop",
        "0.01",
        "--algorithm",
        "jacobi",
        "--quiet",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
}

#[test]
fn an_fmu_error_names_the_instance_the_call_the_time_and_the_fmus_message() {
    let ssp = ssp_path();
    let out = ssprun(&[
        "run",
        ssp.to_str().unwrap(),
        "--set",
        "plant.J_x=-1",
        "--quiet",
    ]);
    assert_eq!(out.status.code(), Some(4), "{}", stderr(&out));
    let err = stderr(&out);
    assert!(
        err.contains("plant: fmi2Set at t = 0 s returned fmi2Error for plant.J_x = -1 (from --set); the FMU logged: "),
        "{err}"
    );
    assert!(err.contains("J_x = -1: must be >="), "{err}");

    // A step the plant refuses (gimbal lock under a disturbance the saturated command cannot
    // hold): the error names the step, and the rows up to it are in the CSV.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("lock.csv");
    let out = ssprun(&[
        "run",
        ssp.to_str().unwrap(),
        "--set",
        "plant.d_tau_y=20",
        "--set",
        "controller.u_max=0.01",
        "--stop",
        "5",
        "--signals",
        "plant.theta",
        "--output",
        path.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(out.status.code(), Some(4), "{}", stderr(&out));
    let err = stderr(&out);
    let rows = csv(&path);
    let last = &rows[rows.len() - 1][0];
    assert!(
        err.contains(&format!(
            "plant: fmi2DoStep at t = {last} s returned fmi2Discard; the FMU logged: "
        )),
        "{err} (last row at {last})"
    );
    assert!(err.contains("gimbal lock"), "{err}");
    assert!(rows.len() > 10 && last.parse::<f64>().unwrap() < 5.0);
}

#[test]
fn an_enumeration_is_set_by_item_name_or_number() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = ssp_path();
    let run = |mode: &str| {
        let path = dir.path().join(format!("{mode}.csv"));
        let set = format!("controller.mode={mode}");
        let out = ssprun(&[
            "run",
            ssp.to_str().unwrap(),
            "--stop",
            "0.5",
            "--set",
            &set,
            "--signals",
            "plant.phi,plant.theta,controller.u_y",
            "--output",
            path.to_str().unwrap(),
            "--quiet",
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        csv(&path)
    };
    let reduced = run("reduced");
    assert_eq!(reduced, run("2"));
    assert_ne!(reduced, run("proposed"));
    assert_eq!(
        reduced[0],
        ["time", "plant.phi", "plant.theta", "controller.u_y"]
    );
    let out = ssprun(&[
        "run",
        ssp.to_str().unwrap(),
        "--set",
        "controller.mode=fast",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("\"fast\" is no item of ControlMode: proposed (1), reduced (2)"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn one_row_per_communication_point_the_last_exactly_at_the_stop_time() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.csv");
    let ssp = ssp_path();
    let out = ssprun(&[
        "run",
        ssp.to_str().unwrap(),
        "--step",
        "0.1",
        "--stop",
        "0.25",
        "--output",
        path.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let rows = csv(&path);
    let times: Vec<&str> = rows[1..].iter().map(|r| r[0].as_str()).collect();
    assert_eq!(times, ["0", "0.1", "0.2", "0.25"]);
    // Every output by default, of the three FMUs, as their committed model descriptions count them.
    let outputs: usize = [
        "AttitudeReference",
        "HosmdoAttitudeController",
        "QuadrotorAttitudePlant",
    ]
    .iter()
    .map(|m| {
        let path = format!("{}/../modelDescription/{m}.xml", env!("CARGO_MANIFEST_DIR"));
        let xml = std::fs::read_to_string(&path).unwrap();
        xml.matches("causality=\"output\"").count()
    })
    .sum();
    assert!(outputs > 60, "{outputs}");
    assert_eq!(rows[0].len(), 1 + outputs);
    assert_eq!(rows[0][1], "reference.phi_ref");
    assert!(rows.iter().all(|r| r.len() == rows[0].len()));

    // Without --output nothing is written.
    let cwd = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ssprun"))
        .args(["run", ssp.to_str().unwrap(), "--stop", "0.1", "--quiet"])
        .current_dir(cwd.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(std::fs::read_dir(cwd.path()).unwrap().count(), 0);
}

#[test]
fn info_lists_variables_enumeration_items_connections_and_bindings() {
    let out = ssprun(&["info", ssp_path().to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    for needle in [
        "component controller: HosmdoAttitudeController",
        "reduced = 2",
        "virtual_sensor = 2",
        "controller.u_x -> plant.u_x",
        // The plant's set holds the scenario alone (a swapped plant keeps its own parameters).
        "resources/plant.ssv bound to plant: 3 values",
        "d_tau_y = -0.05 N.m",
        "step 0.001 s (osp:FixedStepAlgorithm)",
    ] {
        assert!(text.contains(needle), "no {needle:?} in\n{text}");
    }
    let u_x = text
        .lines()
        .find(|l| l.trim_start().starts_with("u_x "))
        .unwrap();
    assert!(
        u_x.contains("output") && u_x.contains("Real") && u_x.contains("N.m"),
        "{u_x}"
    );
}

#[test]
fn an_extra_parameter_set_binds_at_system_or_component_level() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = ssp_path();
    let ssv = |name: &str, params: &str| {
        let path = dir.path().join(name);
        let text = format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{name}">
  <ssv:Parameters>{params}</ssv:Parameters>
</ssv:ParameterSet>"#
        );
        std::fs::write(&path, text).unwrap();
        path.to_str().unwrap().to_string()
    };
    let theta = |prefix: &str| {
        format!(r#"<ssv:Parameter name="{prefix}theta_0"><ssv:Real value="0.1"/></ssv:Parameter>"#)
    };
    let system_level = ssv("system.ssv", &theta("plant."));
    let component_level = format!("plant={}", ssv("plant.ssv", &theta("")));
    let run = |extra: &[&str]| {
        let path = dir.path().join("out.csv");
        let mut args = vec![
            "run",
            ssp.to_str().unwrap(),
            "--stop",
            "0.1",
            "--signals",
            "plant.theta,controller.u_y",
            "--output",
            path.to_str().unwrap(),
            "--quiet",
        ];
        args.extend_from_slice(extra);
        let out = ssprun(&args);
        assert!(out.status.success(), "{}", stderr(&out));
        csv(&path)
    };
    let by_set = run(&["--set", "plant.theta_0=0.1"]);
    assert_ne!(by_set, run(&[]));
    assert_eq!(by_set, run(&["--ssv", &system_level]));
    assert_eq!(by_set, run(&["--ssv", &component_level]));

    let missing = format!(
        "plant={}",
        ssv(
            "bad.ssv",
            r#"<ssv:Parameter name="mass"><ssv:Real value="1"/></ssv:Parameter>"#
        )
    );
    let out = ssprun(&[
        "run",
        ssp.to_str().unwrap(),
        "--ssv",
        &missing,
        "--stop",
        "0.1",
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("plant.mass: bound by ")
            && stderr(&out).contains("QuadrotorAttitudePlant has no such variable"),
        "{}",
        stderr(&out)
    );
}

/// The records of an `.npy` file ssprun wrote: field names and rows of f64.
fn npy(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00");
    let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let header = std::str::from_utf8(&bytes[10..10 + len]).unwrap();
    assert_eq!((10 + len) % 64, 0, "{header}");
    let names: Vec<String> = header
        .split("('")
        .skip(1)
        .map(|f| f.split('\'').next().unwrap().to_string())
        .collect();
    let count: usize = header
        .split("'shape': (")
        .nth(1)
        .and_then(|s| s.split(',').next())
        .unwrap()
        .parse()
        .unwrap();
    let data = &bytes[10 + len..];
    assert_eq!(data.len(), count * names.len() * 8);
    let rows = data
        .chunks(names.len() * 8)
        .map(|r| {
            r.chunks(8)
                .map(|v| f64::from_le_bytes(v.try_into().unwrap()))
                .collect()
        })
        .collect();
    (names, rows)
}

#[test]
fn an_npy_output_holds_the_csvs_values_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = ssp_path();
    let run = |file: &str| {
        let path = dir.path().join(file);
        let out = ssprun(&[
            "run",
            ssp.to_str().unwrap(),
            "--stop",
            "0.5",
            "--signals",
            "plant.theta,controller.u_y,reference.theta_ref_d1",
            "--output",
            path.to_str().unwrap(),
            "--quiet",
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        path
    };
    let rows = csv(&run("run.csv"));
    let (names, records) = npy(&run("run.npy"));
    assert_eq!(names, rows[0]);
    assert_eq!(records.len(), rows.len() - 1);
    assert_eq!(records.len(), 501);
    for (record, row) in records.iter().zip(&rows[1..]) {
        let text: Vec<f64> = row.iter().map(|v| v.parse().unwrap()).collect();
        assert_eq!(
            record.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            text.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
    }
}

#[test]
fn a_limit_stops_the_run_with_exit_code_6_and_keeps_the_rows_up_to_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.npy");
    let ssp = ssp_path();
    // The reduced controller at T_a = 0.7 s diverges within seconds.
    let out = ssprun(&[
        "run",
        ssp.to_str().unwrap(),
        "--set",
        "controller.mode=reduced",
        "--set",
        "plant.T_a=0.7",
        "--set",
        "controller.T_a=0.7",
        "--limit",
        "plant.phi=1.0",
        "--limit",
        "plant.theta=1.0",
        "--signals",
        "plant.phi,plant.theta",
        "--output",
        path.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(out.status.code(), Some(6), "{}", stderr(&out));
    let message = stderr(&out);
    assert!(message.contains("exceeds the limit 1 at t = "), "{message}");
    let (_, rows) = npy(&path);
    let last = rows.last().unwrap();
    assert!(last[0] > 1.0 && last[0] < 50.0, "{last:?}");
    assert!(last[1].abs() > 1.0 || last[2].abs() > 1.0, "{last:?}");
    assert!(rows[..rows.len() - 1]
        .iter()
        .all(|r| r[1].abs() <= 1.0 && r[2].abs() <= 1.0));
    assert!(message.contains(&format!("t = {} s", last[0])), "{message}");

    for (limit, why) in [
        ("plant.phi", "expected COMPONENT.VARIABLE=BOUND"),
        ("plant.phi=-1", "the bound must be a number >= 0"),
        ("plant.nope=1", "--limit"),
    ] {
        let out = ssprun(&["run", ssp.to_str().unwrap(), "--limit", limit, "--quiet"]);
        assert_eq!(out.status.code(), Some(2), "{limit}: {}", stderr(&out));
        assert!(stderr(&out).contains(why), "{limit}: {}", stderr(&out));
    }
}
