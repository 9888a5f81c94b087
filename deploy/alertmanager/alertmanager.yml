# Alertmanager of the compose stack: who is told what. Every M²-Occ alert carries severity "page" (wake
# someone: a camera dark on a vehicle, a service down or failing) or "ticket" (look during the day: a stale
# vehicle, slow or refusing instances, lost events). Fill in the receivers' integrations (pagerduty_configs,
# slack_configs, webhook_configs, ...); as shipped they notify nobody, and the Alertmanager UI (:9093) shows
# every alert. One notification per vehicle x camera (or per instance), so one dark camera is one page.
route:
  receiver: ticket
  group_by: [alertname, vehicle, camera, instance]
  group_wait: 30s
  group_interval: 5m
  repeat_interval: 4h
  routes:
    - matchers: ['severity="page"']
      receiver: page
      repeat_interval: 1h
inhibit_rules:
  # a service that is down also stops every vehicle's frames: page for the service, not for each vehicle
  - source_matchers: ['alertname="M2OccServiceDown"']
    target_matchers: ['alertname="M2OccVehicleStale"']
receivers:
  - name: page
  - name: ticket
