\ family: core.visit_routes
\ equations: (2.13)-(2.14) valid inequality
\ mission: visit-cuts
\ components: route_flow, route_balance, route_visit, route_source
\ rows: 30
core.route_balance[UAV-1,s,W1,1]: -1 core.route_flow[UAV-1,s,W1,1,s,W1,2] -1 core.route_flow[UAV-1,s,W1,1,snk,,0] -1 core.route_flow[UAV-1,s,W1,1,v,W3,3] +1 core.route_flow[UAV-1,v,W1,1,s,W1,1] == 0
core.route_balance[UAV-1,s,W1,2]: +1 core.route_flow[UAV-1,s,W1,1,s,W1,2] -1 core.route_flow[UAV-1,s,W1,2,s,W1,3] -1 core.route_flow[UAV-1,s,W1,2,snk,,0] -1 core.route_flow[UAV-1,s,W1,2,v,W2,2] +1 core.route_flow[UAV-1,v,W1,2,s,W1,2] == 0
core.route_balance[UAV-1,s,W1,3]: +1 core.route_flow[UAV-1,s,W1,2,s,W1,3] -1 core.route_flow[UAV-1,s,W1,3,s,W1,4] -1 core.route_flow[UAV-1,s,W1,3,snk,,0] -1 core.route_flow[UAV-1,s,W1,3,v,W2,3] +1 core.route_flow[UAV-1,v,W1,3,s,W1,3] == 0
core.route_balance[UAV-1,s,W1,4]: +1 core.route_flow[UAV-1,s,W1,3,s,W1,4] -1 core.route_flow[UAV-1,s,W1,4,s,W1,5] -1 core.route_flow[UAV-1,s,W1,4,snk,,0] -1 core.route_flow[UAV-1,s,W1,4,v,W2,4] == 0
core.route_balance[UAV-1,s,W1,5]: +1 core.route_flow[UAV-1,s,W1,4,s,W1,5] -1 core.route_flow[UAV-1,s,W1,5,s,W1,6] -1 core.route_flow[UAV-1,s,W1,5,snk,,0] == 0
core.route_balance[UAV-1,s,W1,6]: +1 core.route_flow[UAV-1,s,W1,5,s,W1,6] -1 core.route_flow[UAV-1,s,W1,6,snk,,0] == 0
core.route_balance[UAV-1,s,W2,2]: -1 core.route_flow[UAV-1,s,W2,2,s,W2,3] -1 core.route_flow[UAV-1,s,W2,2,snk,,0] -1 core.route_flow[UAV-1,s,W2,2,v,W1,3] +1 core.route_flow[UAV-1,v,W2,2,s,W2,2] == 0
core.route_balance[UAV-1,s,W2,3]: +1 core.route_flow[UAV-1,s,W2,2,s,W2,3] -1 core.route_flow[UAV-1,s,W2,3,s,W2,4] -1 core.route_flow[UAV-1,s,W2,3,snk,,0] +1 core.route_flow[UAV-1,v,W2,3,s,W2,3] == 0
core.route_balance[UAV-1,s,W2,4]: +1 core.route_flow[UAV-1,s,W2,3,s,W2,4] -1 core.route_flow[UAV-1,s,W2,4,s,W2,5] -1 core.route_flow[UAV-1,s,W2,4,snk,,0] +1 core.route_flow[UAV-1,v,W2,4,s,W2,4] == 0
core.route_balance[UAV-1,s,W2,5]: +1 core.route_flow[UAV-1,s,W2,4,s,W2,5] -1 core.route_flow[UAV-1,s,W2,5,s,W2,6] -1 core.route_flow[UAV-1,s,W2,5,snk,,0] == 0
core.route_balance[UAV-1,s,W2,6]: +1 core.route_flow[UAV-1,s,W2,5,s,W2,6] -1 core.route_flow[UAV-1,s,W2,6,snk,,0] == 0
core.route_balance[UAV-1,s,W3,3]: -1 core.route_flow[UAV-1,s,W3,3,s,W3,4] -1 core.route_flow[UAV-1,s,W3,3,snk,,0] +1 core.route_flow[UAV-1,v,W3,3,s,W3,3] == 0
core.route_balance[UAV-1,s,W3,4]: +1 core.route_flow[UAV-1,s,W3,3,s,W3,4] -1 core.route_flow[UAV-1,s,W3,4,s,W3,5] -1 core.route_flow[UAV-1,s,W3,4,snk,,0] == 0
core.route_balance[UAV-1,s,W3,5]: +1 core.route_flow[UAV-1,s,W3,4,s,W3,5] -1 core.route_flow[UAV-1,s,W3,5,s,W3,6] -1 core.route_flow[UAV-1,s,W3,5,snk,,0] == 0
core.route_balance[UAV-1,s,W3,6]: +1 core.route_flow[UAV-1,s,W3,5,s,W3,6] -1 core.route_flow[UAV-1,s,W3,6,snk,,0] == 0
core.route_balance[UAV-1,v,W1,1]: +1 core.route_flow[UAV-1,src,,0,v,W1,1] -1 core.route_flow[UAV-1,v,W1,1,s,W1,1] == 0
core.route_balance[UAV-1,v,W1,2]: +1 core.route_flow[UAV-1,src,,0,v,W1,2] -1 core.route_flow[UAV-1,v,W1,2,s,W1,2] == 0
core.route_balance[UAV-1,v,W1,3]: +1 core.route_flow[UAV-1,s,W2,2,v,W1,3] +1 core.route_flow[UAV-1,src,,0,v,W1,3] -1 core.route_flow[UAV-1,v,W1,3,s,W1,3] == 0
core.route_balance[UAV-1,v,W2,2]: +1 core.route_flow[UAV-1,s,W1,2,v,W2,2] +1 core.route_flow[UAV-1,src,,0,v,W2,2] -1 core.route_flow[UAV-1,v,W2,2,s,W2,2] == 0
core.route_balance[UAV-1,v,W2,3]: +1 core.route_flow[UAV-1,s,W1,3,v,W2,3] +1 core.route_flow[UAV-1,src,,0,v,W2,3] -1 core.route_flow[UAV-1,v,W2,3,s,W2,3] == 0
core.route_balance[UAV-1,v,W2,4]: +1 core.route_flow[UAV-1,s,W1,4,v,W2,4] +1 core.route_flow[UAV-1,src,,0,v,W2,4] -1 core.route_flow[UAV-1,v,W2,4,s,W2,4] == 0
core.route_balance[UAV-1,v,W3,3]: +1 core.route_flow[UAV-1,s,W1,1,v,W3,3] +1 core.route_flow[UAV-1,src,,0,v,W3,3] -1 core.route_flow[UAV-1,v,W3,3,s,W3,3] == 0
core.route_source[UAV-1]: +1 core.route_flow[UAV-1,src,,0,snk,,0] +1 core.route_flow[UAV-1,src,,0,v,W1,1] +1 core.route_flow[UAV-1,src,,0,v,W1,2] +1 core.route_flow[UAV-1,src,,0,v,W1,3] +1 core.route_flow[UAV-1,src,,0,v,W2,2] +1 core.route_flow[UAV-1,src,,0,v,W2,3] +1 core.route_flow[UAV-1,src,,0,v,W2,4] +1 core.route_flow[UAV-1,src,,0,v,W3,3] == 1
core.route_visit[UAV-1,W1,1]: -1 core.d[UAV-1,W1,1] +1 core.route_flow[UAV-1,src,,0,v,W1,1] == 0
core.route_visit[UAV-1,W1,2]: -1 core.d[UAV-1,W1,2] +1 core.route_flow[UAV-1,src,,0,v,W1,2] == 0
core.route_visit[UAV-1,W1,3]: -1 core.d[UAV-1,W1,3] +1 core.route_flow[UAV-1,s,W2,2,v,W1,3] +1 core.route_flow[UAV-1,src,,0,v,W1,3] == 0
core.route_visit[UAV-1,W2,2]: -1 core.d[UAV-1,W2,2] +1 core.route_flow[UAV-1,s,W1,2,v,W2,2] +1 core.route_flow[UAV-1,src,,0,v,W2,2] == 0
core.route_visit[UAV-1,W2,3]: -1 core.d[UAV-1,W2,3] +1 core.route_flow[UAV-1,s,W1,3,v,W2,3] +1 core.route_flow[UAV-1,src,,0,v,W2,3] == 0
core.route_visit[UAV-1,W2,4]: -1 core.d[UAV-1,W2,4] +1 core.route_flow[UAV-1,s,W1,4,v,W2,4] +1 core.route_flow[UAV-1,src,,0,v,W2,4] == 0
core.route_visit[UAV-1,W3,3]: -1 core.d[UAV-1,W3,3] +1 core.route_flow[UAV-1,s,W1,1,v,W3,3] +1 core.route_flow[UAV-1,src,,0,v,W3,3] == 0
\ variables: 47
core.route_flow[UAV-1,s,W1,1,s,W1,2]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,1,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,1,v,W3,3]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,2,s,W1,3]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,2,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,2,v,W2,2]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,3,s,W1,4]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,3,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,3,v,W2,3]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,4,s,W1,5]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,4,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,4,v,W2,4]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,5,s,W1,6]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,5,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W1,6,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,2,s,W2,3]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,2,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,2,v,W1,3]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,3,s,W2,4]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,3,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,4,s,W2,5]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,4,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,5,s,W2,6]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,5,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W2,6,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W3,3,s,W3,4]: continuous [0, 1]
core.route_flow[UAV-1,s,W3,3,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W3,4,s,W3,5]: continuous [0, 1]
core.route_flow[UAV-1,s,W3,4,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W3,5,s,W3,6]: continuous [0, 1]
core.route_flow[UAV-1,s,W3,5,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,s,W3,6,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,src,,0,snk,,0]: continuous [0, 1]
core.route_flow[UAV-1,src,,0,v,W1,1]: continuous [0, 1]
core.route_flow[UAV-1,src,,0,v,W1,2]: continuous [0, 1]
core.route_flow[UAV-1,src,,0,v,W1,3]: continuous [0, 1]
core.route_flow[UAV-1,src,,0,v,W2,2]: continuous [0, 1]
core.route_flow[UAV-1,src,,0,v,W2,3]: continuous [0, 1]
core.route_flow[UAV-1,src,,0,v,W2,4]: continuous [0, 1]
core.route_flow[UAV-1,src,,0,v,W3,3]: continuous [0, 1]
core.route_flow[UAV-1,v,W1,1,s,W1,1]: continuous [0, 1]
core.route_flow[UAV-1,v,W1,2,s,W1,2]: continuous [0, 1]
core.route_flow[UAV-1,v,W1,3,s,W1,3]: continuous [0, 1]
core.route_flow[UAV-1,v,W2,2,s,W2,2]: continuous [0, 1]
core.route_flow[UAV-1,v,W2,3,s,W2,3]: continuous [0, 1]
core.route_flow[UAV-1,v,W2,4,s,W2,4]: continuous [0, 1]
core.route_flow[UAV-1,v,W3,3,s,W3,3]: continuous [0, 1]
