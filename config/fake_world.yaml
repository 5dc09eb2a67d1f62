# Parameters of the fake world node.
/**/fake_world:
  ros__parameters:
    scenario: ''
    physics_step: 0.02
    cmd_timeout: 0.5
    lockstep: false
    lockstep_period: 0.1
    lockstep_timeout: 0.5
    publish_rate: 50.0
    frame_id: odom
    child_frame_id: base_link
    trajectory_file: ''
    per_goal_runs: true
    odom_noise: 0.0
    track_noise: 0.0
    track_dropout: 0.0
    message_delay: 0.0
    cmd_loss: 0.0
    fault_seed: 0
    perception: tracks
    scan_preset: ''
    scan_rate: 10.0
    scan_fov: 270.0
    scan_beams: 720
    scan_range_min: 0.1
    scan_range_max: 30.0
    scan_noise: 0.01
    scan_dropout: 0.0
    laser_frame: laser
