apiVersion: v1
kind: ConfigMap
metadata:
  name: m2occ-zenoh
  labels: {app.kubernetes.io/name: m2occ}
data:
  # The services connect to this router as Zenoh clients over mutual TLS (see zenoh-router.yaml); their certificate
  # and the fleet CA come from the Secret m2occ-zenoh-tls (README "Operating it"), mounted at /zenoh-tls.
  M2OCC_ZENOH_MODE: client
  M2OCC_ZENOH_CONNECT: tls/m2occ-zenoh-router:7447
  M2OCC_ZENOH_TLS_ROOT_CA: /zenoh-tls/ca.pem
  M2OCC_ZENOH_TLS_CERT: /zenoh-tls/m2occ-serve.pem
  M2OCC_ZENOH_TLS_KEY: /zenoh-tls/m2occ-serve-key.pem
  # deploy/zenoh/router.json5, byte for byte (tests/unit/test_deploy.py checks it): write the roles there with
  # m2occ zenoh-acl --write, then copy it here.
  router.json5: |
    // Zenoh router for an M²-Occ fleet: services and monitors connect to it as clients, over mutual TLS only
    //   m2occ serve   --zenoh-mode client --zenoh-connect tls/<router>:7447   (M2OCC_ZENOH_TLS_ROOT_CA / _CERT / _KEY)
    //   m2occ monitor --mode client --connect tls/<router>:7447 --zenoh-tls-root-ca ... --zenoh-tls-cert ... --zenoh-tls-key ...
    // The certificates are read from /etc/zenoh/tls (the Kubernetes Secret zenoh-tls, the compose stack's certs
    // folder; deploy/zenoh/router.py --certs DIR reads them from DIR). Make a lab fleet's with deploy/zenoh/make_certs.py.
    {
      mode: "router",
      listen: {
        endpoints: ["tls/0.0.0.0:7447"],
      },
      scouting: {
        // explicit endpoints only: no multicast discovery across the cluster network
        multicast: { enabled: false },
        gossip: { enabled: true },
      },
      timestamping: {
        enabled: { router: true, peer: false, client: false },
      },
      transport: {
        link: {
          // only TLS links, and only from certificates the fleet's CA signed: a client without one is refused
          protocols: ["tls"],
          tls: {
            root_ca_certificate: "/etc/zenoh/tls/ca.pem",
            listen_certificate: "/etc/zenoh/tls/router.pem",
            listen_private_key: "/etc/zenoh/tls/router-key.pem",
            connect_certificate: "/etc/zenoh/tls/router.pem",
            connect_private_key: "/etc/zenoh/tls/router-key.pem",
            enable_mtls: true,
          },
        },
      },
      // Who may do what under the fleet's prefix, by certificate common name (m2occ.monitor.zenoh_acl: the roles).
      // m2occ zenoh-acl: begin (written by: m2occ zenoh-acl --instances m2occ-a m2occ-b 'm2occ-serve:m2occ-serve-$*' --monitors m2occ-monitor --ros2-readers ros2-reader; edit the roles there, not here)
      access_control: {
        "enabled": true,
        "default_permission": "deny",
        "rules": [
          {"id": "instance-0-sends", "permission": "allow", "flows": ["ingress"], "messages": ["put", "reply", "declare_queryable", "liveliness_token"], "key_exprs": ["m2occ/fleet/frames/*/m2occ-a", "m2occ/svc/m2occ-a/health", "m2occ/fleet/*/views", "m2occ/fleet/frames/*/m2occ-a/@adv/**", "m2occ/svc/m2occ-a/health/@adv/**", "m2occ/svc/m2occ-a/alive"]},
          {"id": "instance-0-is-asked", "permission": "allow", "flows": ["egress"], "messages": ["query", "declare_subscriber", "liveliness_token"], "key_exprs": ["m2occ/fleet/frames/*/*", "m2occ/svc/*/health", "m2occ/fleet/*/views", "m2occ/fleet/frames/*/*/@adv/**", "m2occ/svc/*/health/@adv/**"]},
          {"id": "instance-0-ros2-sends", "permission": "allow", "flows": ["ingress"], "messages": ["put", "liveliness_token"], "key_exprs": ["*/diagnostics/**", "@ros2_lv/*/**"]},
          {"id": "instance-1-sends", "permission": "allow", "flows": ["ingress"], "messages": ["put", "reply", "declare_queryable", "liveliness_token"], "key_exprs": ["m2occ/fleet/frames/*/m2occ-b", "m2occ/svc/m2occ-b/health", "m2occ/fleet/*/views", "m2occ/fleet/frames/*/m2occ-b/@adv/**", "m2occ/svc/m2occ-b/health/@adv/**", "m2occ/svc/m2occ-b/alive"]},
          {"id": "instance-1-is-asked", "permission": "allow", "flows": ["egress"], "messages": ["query", "declare_subscriber", "liveliness_token"], "key_exprs": ["m2occ/fleet/frames/*/*", "m2occ/svc/*/health", "m2occ/fleet/*/views", "m2occ/fleet/frames/*/*/@adv/**", "m2occ/svc/*/health/@adv/**"]},
          {"id": "instance-1-ros2-sends", "permission": "allow", "flows": ["ingress"], "messages": ["put", "liveliness_token"], "key_exprs": ["*/diagnostics/**", "@ros2_lv/*/**"]},
          {"id": "instance-2-sends", "permission": "allow", "flows": ["ingress"], "messages": ["put", "reply", "declare_queryable", "liveliness_token"], "key_exprs": ["m2occ/fleet/frames/*/m2occ-serve-$*", "m2occ/svc/m2occ-serve-$*/health", "m2occ/fleet/*/views", "m2occ/fleet/frames/*/m2occ-serve-$*/@adv/**", "m2occ/svc/m2occ-serve-$*/health/@adv/**", "m2occ/svc/m2occ-serve-$*/alive"]},
          {"id": "instance-2-is-asked", "permission": "allow", "flows": ["egress"], "messages": ["query", "declare_subscriber", "liveliness_token"], "key_exprs": ["m2occ/fleet/frames/*/*", "m2occ/svc/*/health", "m2occ/fleet/*/views", "m2occ/fleet/frames/*/*/@adv/**", "m2occ/svc/*/health/@adv/**"]},
          {"id": "instance-2-ros2-sends", "permission": "allow", "flows": ["ingress"], "messages": ["put", "liveliness_token"], "key_exprs": ["*/diagnostics/**", "@ros2_lv/*/**"]},
          {"id": "monitor-asks", "permission": "allow", "flows": ["ingress"], "messages": ["declare_subscriber", "query", "declare_liveliness_subscriber", "liveliness_query"], "key_exprs": ["m2occ/fleet/frames/*/*", "m2occ/svc/*/health", "m2occ/fleet/*/views", "m2occ/fleet/frames/*/*/@adv/**", "m2occ/svc/*/health/@adv/**", "m2occ/svc/*/alive"]},
          {"id": "monitor-receives", "permission": "allow", "flows": ["egress"], "messages": ["put", "reply", "liveliness_token", "declare_queryable"], "key_exprs": ["m2occ/fleet/frames/*/*", "m2occ/svc/*/health", "m2occ/fleet/*/views", "m2occ/fleet/frames/*/*/@adv/**", "m2occ/svc/*/health/@adv/**", "m2occ/svc/*/alive"]},
          {"id": "monitor-ros2-sends", "permission": "allow", "flows": ["ingress"], "messages": ["put", "liveliness_token"], "key_exprs": ["*/diagnostics/**", "@ros2_lv/*/**"]},
          {"id": "ros2-reader-asks", "permission": "allow", "flows": ["ingress"], "messages": ["declare_subscriber", "declare_liveliness_subscriber", "liveliness_query"], "key_exprs": ["*/diagnostics/**", "@ros2_lv/*/**"]},
          {"id": "ros2-reader-receives", "permission": "allow", "flows": ["egress"], "messages": ["put", "liveliness_token"], "key_exprs": ["*/diagnostics/**", "@ros2_lv/*/**"]},
        ],
        "subjects": [
          {"id": "instance-0", "cert_common_names": ["m2occ-a"]},
          {"id": "instance-1", "cert_common_names": ["m2occ-b"]},
          {"id": "instance-2", "cert_common_names": ["m2occ-serve"]},
          {"id": "monitor", "cert_common_names": ["m2occ-monitor"]},
          {"id": "ros2-reader", "cert_common_names": ["ros2-reader"]},
        ],
        "policies": [
          {"id": "instance-0", "rules": ["instance-0-sends", "instance-0-is-asked", "instance-0-ros2-sends"], "subjects": ["instance-0"]},
          {"id": "instance-1", "rules": ["instance-1-sends", "instance-1-is-asked", "instance-1-ros2-sends"], "subjects": ["instance-1"]},
          {"id": "instance-2", "rules": ["instance-2-sends", "instance-2-is-asked", "instance-2-ros2-sends"], "subjects": ["instance-2"]},
          {"id": "monitor", "rules": ["monitor-asks", "monitor-receives", "monitor-ros2-sends"], "subjects": ["monitor"]},
          {"id": "ros2-reader", "rules": ["ros2-reader-asks", "ros2-reader-receives"], "subjects": ["ros2-reader"]},
        ],
      },
      // m2occ zenoh-acl: end
    }
