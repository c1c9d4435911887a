\ family: mass_dynamics.ceiling
\ equations: (2.27)
\ mission: mass-nominal
\ components: ceiling
\ rows: 4
mass_dynamics.ceiling[UAV-1,2]: +0.00360947368 core.fuel[UAV-1,2] +1 core.z[UAV-1,2] <= 14.0769474
mass_dynamics.ceiling[UAV-1,3]: +0.00360947368 core.fuel[UAV-1,3] +1 core.z[UAV-1,3] <= 14.0769474
mass_dynamics.ceiling[UAV-1,4]: +0.00360947368 core.fuel[UAV-1,4] +1 core.z[UAV-1,4] <= 14.0769474
mass_dynamics.ceiling[UAV-1,5]: +0.00360947368 core.fuel[UAV-1,5] +1 core.z[UAV-1,5] <= 14.0769474
