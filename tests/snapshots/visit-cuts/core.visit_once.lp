\ family: core.visit_once
\ equations: (2.14)
\ mission: visit-cuts
\ components: visit_once
\ rows: 3
core.visit_once[W1]: +1 core.d[UAV-1,W1,1] +1 core.d[UAV-1,W1,2] +1 core.d[UAV-1,W1,3] <= 1
core.visit_once[W2]: +1 core.d[UAV-1,W2,2] +1 core.d[UAV-1,W2,3] +1 core.d[UAV-1,W2,4] <= 1
core.visit_once[W3]: +1 core.d[UAV-1,W3,3] <= 1
