format: matsmi-results-manifest/3
studies:
  bayes-vs-spiral:
    regenerated_at:
      commit: 735ecf0
      date: '2026-12-20'
      command: python -m studies.regenerate bayes-vs-spiral --update
    steps:
    - command: python -m studies.bayes_vs_spiral --episodes 500 --out docs/results/bayes-vs-spiral/bayes_vs_spiral.json
      files:
        bayes-vs-spiral/bayes_vs_spiral.json: 9b313ee9fe6c6b921f508836adbf148a 1639 git
  calibration:
    regenerated_at:
      commit: 4a669dc
      date: '2026-12-20'
      command: python -m studies.regenerate calibration --update
    steps:
    - command: python -m studies.calibrate_spiral --episodes 1000 --out docs/results/calibration/calibration.json
      files:
        calibration/calibration.json: d5c531417743dccfff8def00e8e47f70 5678 git
  cases:
    regenerated_at:
      commit: b2bbb90
      date: '2026-12-21'
      command: python -m studies.regenerate cases --update
    steps:
    - command: matsmi evaluate --policy all --case piw-new-jersey --episodes 1000 --seed 0 --out docs/results/cases/piw-new-jersey
      files:
        cases/piw-new-jersey/detection_curves.json: e6baf22e62e3d47abac8c7b34a60b6c2 7349 remade
        cases/piw-new-jersey/detection_curves.png: bf19c174be5fad4f0d4393810ed86e20 77890 remade
        cases/piw-new-jersey/episodes.csv: b8b671065283503a9866c49ce8c95e62 347875 remade
        cases/piw-new-jersey/results.json: 590121d8c00fc6998941fc3a2a6f0c9f 19728 remade
        cases/piw-new-jersey/table.md: 86cb82bb0d014d68b0c4485977991118 893 git
    - command: python -m studies.case_results piw-new-jersey docs/results/cases/piw-new-jersey
      files:
        cases/piw-new-jersey-summary.json: 8d50abcf16bbdbeb78f56b6996e83fd3 2623 git
        cases/piw-new-jersey-summary.md: cfcb6912980ad079361a5b6e84dae300 1379 git
        cases/piw-new-jersey.png: d55495501c3e230fa156cc203acad24b 74658 git
    - command: matsmi evaluate --policy all --case liferaft-norway --episodes 1000 --seed 0 --out docs/results/cases/liferaft-norway
      files:
        cases/liferaft-norway/detection_curves.json: cf292e93db7e9730a03b8865fbc784c1 7320 remade
        cases/liferaft-norway/detection_curves.png: fa24d7b0f9639c2d7de577389f99add6 84361 remade
        cases/liferaft-norway/episodes.csv: 2718394d0bf8155968f8e7d828fed3a0 345049 remade
        cases/liferaft-norway/results.json: a0b505743fcb19c335035eb7624bf157 19645 remade
        cases/liferaft-norway/table.md: c4fc6f63a96c4b8814e8e872c86b96e0 892 git
    - command: python -m studies.case_results liferaft-norway docs/results/cases/liferaft-norway
      files:
        cases/liferaft-norway-summary.json: 1a4a87f1b980f2b876df8f44307ce992 2556 git
        cases/liferaft-norway-summary.md: f340284b3f73f6d2e49c89cee3871844 1381 git
        cases/liferaft-norway.png: bdb3b75c6072ddab1df12e9409bb55a2 70875 git
  information-cases:
    regenerated_at:
      commit: 74bfe4d
      date: '2026-12-21'
      command: python -m studies.regenerate information-cases --update
    steps:
    - command: python -m studies.information --cases liferaft-norway piw-new-jersey --episodes 1000 --seed 7 --out docs/results/information/cases-pinger.json
      files:
        information/cases-pinger.json: a3f5f416f423a3e07b03c77ab79ddaaf 2736 git
  information-cases-currents:
    regenerated_at:
      commit: f082ea3
      date: '2026-12-21'
      command: python -m studies.regenerate information-cases-currents --update
    steps:
    - command: python -m studies.information --cases liferaft-norway piw-new-jersey --case-world measured-currents --episodes 1000 --seed 7 --out docs/results/information/cases-currents.json
      files:
        information/cases-currents.json: 0155606b47d005cb17329f97cee50c70 7677 git
  information-currents:
    regenerated_at:
      commit: 44d1af9
      date: '2026-12-20'
      command: python -m studies.regenerate information-currents --update
    steps:
    - command: python -m studies.information --worlds measured-currents --episodes 1000 --seed 7 --out docs/results/information/measured-currents.json
      files:
        information/measured-currents.json: 76ca7650f8a5fb9893e38df13e94faf6 3183 git
  information-currents-ablations:
    regenerated_at:
      commit: e8772ab
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-ablations --update
    steps:
    - command: python -m studies.information --worlds measured-currents --speeds 2 --episodes 1000 --seed 7 --ablations --out docs/results/information/measured-currents-ablations.json
      files:
        information/measured-currents-ablations.json: 4c67994f50127b97789b504ce0a73fc9 4200 git
  information-currents-heading:
    recorded_at:
      commit: fdce396
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-heading --record-as-is ... (nothing rerun)
    steps:
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-heading-2-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-2-s0 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-2mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-currents-heading-2mps-s0/detection_curves.json: dfa9ee1c06457fc11abaf5bd0b6a622b 11276 remade
        information/mappo-currents-heading-2mps-s0/detection_curves.png: a3fcebfa05f19a752fcc2c6b1552237f 53020 remade
        information/mappo-currents-heading-2mps-s0/episodes.csv: 75ae16db7b0d4901b801783317f271c0 68179 remade
        information/mappo-currents-heading-2mps-s0/results.json: fe74f44e73b156930fa6b6b6caad6a61 8914 remade
        information/mappo-currents-heading-2mps-s0/table.md: ff7272361decfd586a7bc7a4cbbae9a7 302 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-currents-heading-2-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-2-s1 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-2mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-currents-heading-2mps-s1/detection_curves.json: c5cf47dd460bdfefc99b265b4a1f0c1b 11273 remade
        information/mappo-currents-heading-2mps-s1/detection_curves.png: 064d0857ba7ac5c99ea3c864cdd19e80 52857 remade
        information/mappo-currents-heading-2mps-s1/episodes.csv: d22d6091f9785e6d12e950699bd2ebb3 68216 remade
        information/mappo-currents-heading-2mps-s1/results.json: 95ce3f0e2279c9df6916eb542108fdeb 8911 remade
        information/mappo-currents-heading-2mps-s1/table.md: 745f20cf82dead63956fcc0991adc00d 302 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-currents-heading-2-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-2-s2 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-2mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-currents-heading-2mps-s2/detection_curves.json: 594d97f75fcde56d8039c302d0c14137 11256 remade
        information/mappo-currents-heading-2mps-s2/detection_curves.png: 363f239f9f1700d7f4bea5f84bd0c8f6 52123 remade
        information/mappo-currents-heading-2mps-s2/episodes.csv: 9f7b2360cab232122588cd44f7d1a559 68274 remade
        information/mappo-currents-heading-2mps-s2/results.json: 32ee5961d48acf387e2254d01d351a45 8903 remade
        information/mappo-currents-heading-2mps-s2/table.md: 79fbfaf132e50b0bd3f8abbf312d0f67 302 remade
  information-currents-learned:
    regenerated_at:
      commit: 7b181a4
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-learned --update
    steps:
    - command: matsmi evaluate --scenario measured-currents --target-speed 2 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/currents-2mps-optimized
      files:
        information/currents-2mps-optimized/detection_curves.json: 226101f25a11442230d3c309c0d7ea6a 11237 remade
        information/currents-2mps-optimized/detection_curves.png: ad7e738070dc609c0ad696c9d1e012bb 51583 remade
        information/currents-2mps-optimized/episodes.csv: 4760343315b2580c2917e2f653f1d2be 42541 remade
        information/currents-2mps-optimized/results.json: 0f82fc51198711997840ecf651924d2c 8728 remade
        information/currents-2mps-optimized/table.md: 1b7e16119a64272cbd2e1876304a25b9 276 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 2 --policy replan --episodes 1000 --seed 7 --out docs/results/information/currents-2mps-replan
      files:
        information/currents-2mps-replan/detection_curves.json: 3cada5093b72e42cc265d1d948886975 11243 remade
        information/currents-2mps-replan/detection_curves.png: e8f97f4c06d7d818ddb109f48cda3c61 50948 remade
        information/currents-2mps-replan/episodes.csv: 9587a5c733944314130a7cbe5826f96b 38864 remade
        information/currents-2mps-replan/results.json: 292056c36d18eb69847a821cf8357001 8742 remade
        information/currents-2mps-replan/table.md: 197613c4f20e5a16225393d8e1d05cd4 273 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-moving-2-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-currents-moving-2-s0 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-2mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-currents-2mps-s0/detection_curves.json: 25083927a226a4fcd57e7dfdd2cca2c8 11262 remade
        information/mappo-currents-2mps-s0/detection_curves.png: a11d23a73cd2d7370bb94fc36b4ef763 53924 remade
        information/mappo-currents-2mps-s0/episodes.csv: c87cf6074f450f6945d6226298640d45 67616 remade
        information/mappo-currents-2mps-s0/results.json: 53bc71c65ef0d849784338ec61d74b53 8898 remade
        information/mappo-currents-2mps-s0/table.md: b8f3a029bb57adc5f98ef3fb9ba781b2 301 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-currents-moving-2-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-currents-moving-2-s1 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-2mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-currents-2mps-s1/detection_curves.json: bc0418b8a80d3d7b3b4ff18548934190 11266 remade
        information/mappo-currents-2mps-s1/detection_curves.png: 83009aabfea1e20d67948cf3531713b5 53875 remade
        information/mappo-currents-2mps-s1/episodes.csv: 0bee056c1d298181dd44f6f55f5b5db9 67563 remade
        information/mappo-currents-2mps-s1/results.json: 2c6524b6b22e080cc2db4fb9a2144a01 8903 remade
        information/mappo-currents-2mps-s1/table.md: bb74aa5703951e751355b18e646e6436 301 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 2 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-currents-moving-2-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-currents-moving-2-s2 --scenario measured-currents --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-2mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-currents-2mps-s2/detection_curves.json: 919deb0039eda221102bc8c1e2e6b36a 11255 remade
        information/mappo-currents-2mps-s2/detection_curves.png: 4008443401f59847af9423363531f88d 53836 remade
        information/mappo-currents-2mps-s2/episodes.csv: e3129c29f4bbc9714c8018bf7505ffa6 67566 remade
        information/mappo-currents-2mps-s2/results.json: b2d490a1a2013a6e2bb75a2a94c1e73d 8901 remade
        information/mappo-currents-2mps-s2/table.md: 6cac3ae59ca91754fdfccbebe960591b 301 remade
  information-currents-speeds:
    regenerated_at:
      commit: 2d1ebf9
      date: '2026-12-21'
      command: python -m studies.regenerate information-currents-speeds --update
    steps:
    - command: matsmi evaluate --scenario measured-currents --target-speed 1 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/currents-1mps-optimized
      files:
        information/currents-1mps-optimized/detection_curves.json: 36994cc34614593e7be47e34130be022 11215 remade
        information/currents-1mps-optimized/detection_curves.png: 16399701b66eee47f621941f3781f05d 51861 remade
        information/currents-1mps-optimized/episodes.csv: f122349b5d4fcf997fdf1ee63d70e399 41424 remade
        information/currents-1mps-optimized/results.json: 21a23d43eda4afb14e2acd39eb24d20e 8700 remade
        information/currents-1mps-optimized/table.md: ce53bc972ce81b74b007994f4bc024fc 276 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 1 --policy replan --episodes 1000 --seed 7 --out docs/results/information/currents-1mps-replan
      files:
        information/currents-1mps-replan/detection_curves.json: ab7c62f29cf0ed53cf28baca68380d5e 11247 remade
        information/currents-1mps-replan/detection_curves.png: af5067f26811f6ba2d44cb1b9094a0da 51495 remade
        information/currents-1mps-replan/episodes.csv: bfece84283cbabbeceab8d846502135f 38193 remade
        information/currents-1mps-replan/results.json: bbe62b48e66ba909ea2e07a52785df3e 8758 remade
        information/currents-1mps-replan/table.md: e883896f9b44450395b4dc8e5b1529f7 273 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-heading-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-1-s0 --scenario measured-currents --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-1mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-currents-heading-1mps-s0/detection_curves.json: 3a3c876344a990b1d36691b0aa8c6e8a 11256 remade
        information/mappo-currents-heading-1mps-s0/detection_curves.png: 83c14a7d775b43837ddbf4df214ee261 53998 remade
        information/mappo-currents-heading-1mps-s0/episodes.csv: 7707c6afdcd1c09c179784161227179c 67540 remade
        information/mappo-currents-heading-1mps-s0/results.json: f77f845cfad6b3695896f967bf418fdf 8880 remade
        information/mappo-currents-heading-1mps-s0/table.md: 96a6d7bbefc5517d0ab4c511a8f7777f 302 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 3 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/currents-3mps-optimized
      files:
        information/currents-3mps-optimized/detection_curves.json: cb6becc60ed508ce710e0e201b582188 11246 remade
        information/currents-3mps-optimized/detection_curves.png: adcd8eaec09540f8c55946c093d03a36 50430 remade
        information/currents-3mps-optimized/episodes.csv: 01917075cf7ddeea19e793add63c0b9a 43005 remade
        information/currents-3mps-optimized/results.json: d905ec6f54314d6733cf79f0ca775b1c 8725 remade
        information/currents-3mps-optimized/table.md: 0bff4a247b9973e9e6136cc0803a5980 276 remade
    - command: matsmi evaluate --scenario measured-currents --target-speed 3 --policy replan --episodes 1000 --seed 7 --out docs/results/information/currents-3mps-replan
      files:
        information/currents-3mps-replan/detection_curves.json: 2ac2ee78c99efc9725861838ba0f2bdd 11235 remade
        information/currents-3mps-replan/detection_curves.png: c9f110ee43dfb888abe47bda3ffa5e13 50888 remade
        information/currents-3mps-replan/episodes.csv: 560bd6d7f14ddf47530a56e08ec78fc0 39397 remade
        information/currents-3mps-replan/results.json: bf48c42f02e939623796a7eefb552886 8731 remade
        information/currents-3mps-replan/table.md: d01fa25d3b064375368fc61b9853f479 273 remade
    - command: matsmi train --algo mappo --scenario measured-currents --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-currents-heading-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        --train-set heading_actions=true && matsmi evaluate --policy runs/mappo-currents-heading-3-s0 --scenario measured-currents --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-currents-heading-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-currents-heading-3mps-s0/detection_curves.json: f9e071cafa1209b3681a3a0c63ff88e9 11272 remade
        information/mappo-currents-heading-3mps-s0/detection_curves.png: c6d890dbd09c716482a3c388552cf68a 52124 remade
        information/mappo-currents-heading-3mps-s0/episodes.csv: 942b1c7942af1a3172418da8643dcdd7 68686 remade
        information/mappo-currents-heading-3mps-s0/results.json: c293aa25d58e3a1d1da06e34cd119b1d 8902 remade
        information/mappo-currents-heading-3mps-s0/table.md: 8a44b0a9b5482da5dad3b1cc65538d3f 302 remade
  information-learned:
    regenerated_at:
      commit: 279d769
      date: '2026-12-21'
      command: python -m studies.regenerate information-learned --update
    steps:
    - command: matsmi evaluate --scenario pinger --target-speed 1 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/pinger-1mps-optimized
      files:
        information/pinger-1mps-optimized/detection_curves.json: ede6def29a3585645aef7364d76c23a8 11226 remade
        information/pinger-1mps-optimized/detection_curves.png: f21eb18180ae8084cfaaa937bbb7244e 50202 remade
        information/pinger-1mps-optimized/episodes.csv: 0813f1e1e662616a4068608a1ddc5f4e 41888 remade
        information/pinger-1mps-optimized/results.json: c7af9e7901340087cb4e48566f7fcce9 8657 remade
        information/pinger-1mps-optimized/table.md: cb985a443b891dc4b25062af77795619 276 remade
    - command: matsmi evaluate --scenario pinger --target-speed 1 --policy replan --episodes 1000 --seed 7 --out docs/results/information/pinger-1mps-replan
      files:
        information/pinger-1mps-replan/detection_curves.json: 270ce1dba4584ada5ae6a7c5aa099566 11244 remade
        information/pinger-1mps-replan/detection_curves.png: 551d3ebcb1a0998e5d3f230461ee0647 50651 remade
        information/pinger-1mps-replan/episodes.csv: c0f92f7b66c156eb23d81b0075a6edea 37300 remade
        information/pinger-1mps-replan/results.json: 8e75f4129c1ca69b722e3114c6da6e09 8689 remade
        information/pinger-1mps-replan/table.md: 3bba825473e9c411b20f54767dd03ef1 270 remade
    - command: matsmi evaluate --scenario pinger --target-speed 3 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/pinger-3mps-optimized
      files:
        information/pinger-3mps-optimized/detection_curves.json: 16e383ac57aca007abca7665394f2372 11248 remade
        information/pinger-3mps-optimized/detection_curves.png: c6e0255973c623dce7993455b2a64286 49213 remade
        information/pinger-3mps-optimized/episodes.csv: b79d4deda0df035e40cb7333738cfd14 43380 remade
        information/pinger-3mps-optimized/results.json: 1404299c1f9229a1c2839dcf715f19c9 8681 remade
        information/pinger-3mps-optimized/table.md: 2b28bac676d9bde90391fc546dd20654 276 remade
    - command: matsmi evaluate --scenario pinger --target-speed 3 --policy replan --episodes 1000 --seed 7 --out docs/results/information/pinger-3mps-replan
      files:
        information/pinger-3mps-replan/detection_curves.json: 64d03d8b41a00be8dd2e272a1d5170c9 11246 remade
        information/pinger-3mps-replan/detection_curves.png: 915ff12496ff70ea7bc31b10ed6a08db 49562 remade
        information/pinger-3mps-replan/episodes.csv: c7d1a0eb270dda57e6ce25101bd616fc 38638 remade
        information/pinger-3mps-replan/results.json: 9adc2b432da6228e18bd41e54f264eca 8690 remade
        information/pinger-3mps-replan/table.md: 502da3b97507ddd04b259af0083452d0 273 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-replan-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-1-s0 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-1mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-replan-1mps-s0/detection_curves.json: 45e439ae87af3934c328a367ad4daf81 11270 remade
        information/mappo-pinger-replan-1mps-s0/detection_curves.png: ce3dd68387bee6ec745f6c1c4aa0a999 52635 remade
        information/mappo-pinger-replan-1mps-s0/episodes.csv: 7ec2c4b5f0b0bee36c4af8952d772772 63410 remade
        information/mappo-pinger-replan-1mps-s0/results.json: e6191d186e2368070c829075195ae459 8832 remade
        information/mappo-pinger-replan-1mps-s0/table.md: e0e8654966f25598353b6bcf774ed824 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-replan-1-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-1-s1 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-1mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-replan-1mps-s1/detection_curves.json: eaee2007ef37c6bd69f62f7ed738363e 11273 remade
        information/mappo-pinger-replan-1mps-s1/detection_curves.png: e1b95b863e76908ea5ec9ee7cd2344cc 52207 remade
        information/mappo-pinger-replan-1mps-s1/episodes.csv: 396de602688320a57d1215ac7667df52 63346 remade
        information/mappo-pinger-replan-1mps-s1/results.json: c4415c52769ee4f5556fc3690829e2e3 8838 remade
        information/mappo-pinger-replan-1mps-s1/table.md: a9b29d63cc7f0a67f2f187287bc38585 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-replan-1-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-1-s2 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-1mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-replan-1mps-s2/detection_curves.json: eb084ae9eaf907243bbc2509ead02e6b 11266 remade
        information/mappo-pinger-replan-1mps-s2/detection_curves.png: 1d7c139cd50926e85b59030e3ad7b2b7 52697 remade
        information/mappo-pinger-replan-1mps-s2/episodes.csv: ecf81c8c73732bc91f3e551b1ab4e71e 63306 remade
        information/mappo-pinger-replan-1mps-s2/results.json: 58a23b8df855cd75f2e41e8e8997acb2 8832 remade
        information/mappo-pinger-replan-1mps-s2/table.md: 77fccf84205203b48be3cc99c5ac2392 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-replan-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-3-s0 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-replan-3mps-s0/detection_curves.json: e93a248d5c18cef2fbda7f5f8252aedf 11275 remade
        information/mappo-pinger-replan-3mps-s0/detection_curves.png: 4ae10d4e827b9c63320bbd248a5acab5 51242 remade
        information/mappo-pinger-replan-3mps-s0/episodes.csv: 6114f4b7d8f68356ba787e50e5b4c53e 64907 remade
        information/mappo-pinger-replan-3mps-s0/results.json: 71773bb59bfd5a453ca00b71cf325552 8834 remade
        information/mappo-pinger-replan-3mps-s0/table.md: 18fffddf09fd509549b7999944794ad4 299 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-replan-3-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-3-s1 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-3mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-replan-3mps-s1/detection_curves.json: f7557e7c1682c61fadc615fd694e5ca6 11270 remade
        information/mappo-pinger-replan-3mps-s1/detection_curves.png: 0bf31eb6c055a56afb3702fcb1f92fe3 51197 remade
        information/mappo-pinger-replan-3mps-s1/episodes.csv: 776e3b76db53230779bff5783287028d 64913 remade
        information/mappo-pinger-replan-3mps-s1/results.json: fc6b2807e3f3a343ed966fb21ae4747e 8863 remade
        information/mappo-pinger-replan-3mps-s1/table.md: b85367d663913201da45a4fc995f8ca2 299 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-replan-3-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=replan && matsmi evaluate --policy
        runs/mappo-pinger-replan-3-s2 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-replan-3mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-replan-3mps-s2/detection_curves.json: 22897b288338d5d8f3c41a02b0646432 11275 remade
        information/mappo-pinger-replan-3mps-s2/detection_curves.png: 8f4c6bb1d55620d04edd340889960afa 51337 remade
        information/mappo-pinger-replan-3mps-s2/episodes.csv: a4de46d196405a4d6e1872e97055cd83 64922 remade
        information/mappo-pinger-replan-3mps-s2/results.json: 8ef67415d21ac42c0be70f802f3b2384 8835 remade
        information/mappo-pinger-replan-3mps-s2/table.md: 1fd2b559f8e5e04c893453d7560ef702 299 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-opt-1-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=optimized && matsmi evaluate
        --policy runs/mappo-pinger-opt-1-s0 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-opt-1mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-opt-1mps-s0/detection_curves.json: 2801b765199cdf6105d810c62e462cac 11256 remade
        information/mappo-pinger-opt-1mps-s0/detection_curves.png: cc42ea9ea2c2ab30c72fe7dcd60700fe 51764 remade
        information/mappo-pinger-opt-1mps-s0/episodes.csv: e3309cf18e92d41ab9433f4dccfad091 61889 remade
        information/mappo-pinger-opt-1mps-s0/results.json: 23929f61da0520cfe9572d39a5f1f3b4 8819 remade
        information/mappo-pinger-opt-1mps-s0/table.md: a5b61927255b299915b7dbf913ace8ea 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-opt-1-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=optimized && matsmi evaluate
        --policy runs/mappo-pinger-opt-1-s1 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-opt-1mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-opt-1mps-s1/detection_curves.json: 3c050caeb9ef1b5f1b628ad2a021500d 11267 remade
        information/mappo-pinger-opt-1mps-s1/detection_curves.png: 4480d858d1c05238561c7a08cb940cfc 51600 remade
        information/mappo-pinger-opt-1mps-s1/episodes.csv: e8ea1c2e788e0fe920c6ceebcc59f60d 61889 remade
        information/mappo-pinger-opt-1mps-s1/results.json: 02883c89935982834cd67694e1fd3cfb 8834 remade
        information/mappo-pinger-opt-1mps-s1/table.md: b159a5de17dffa612db7181195111407 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-opt-1-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --train-set warm_start=optimized && matsmi evaluate
        --policy runs/mappo-pinger-opt-1-s2 --scenario pinger --target-speed 1 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-opt-1mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-opt-1mps-s2/detection_curves.json: 3df5e6118a6dc5130380b487a1e2b989 11261 remade
        information/mappo-pinger-opt-1mps-s2/detection_curves.png: eb309fe2c9e70e96a0aea0c58063ea9b 51922 remade
        information/mappo-pinger-opt-1mps-s2/episodes.csv: 82b1f9683a1481d3924ad79d0cc43801 61734 remade
        information/mappo-pinger-opt-1mps-s2/results.json: 166a81e49fbf48353d16a7a07791b014 8824 remade
        information/mappo-pinger-opt-1mps-s2/table.md: ad0f854c0544338a6658e44f8e13243b 296 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-sectors-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-3-s0 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-sectors-3mps-s0/detection_curves.json: 8382aa8e84ab5893e6e029e550b6436d 11279 remade
        information/mappo-pinger-sectors-3mps-s0/detection_curves.png: 111d0db49870c54331dfc6a1d8081673 51271 remade
        information/mappo-pinger-sectors-3mps-s0/episodes.csv: dadadd595db014148cd4c1e6564de9c0 65797 remade
        information/mappo-pinger-sectors-3mps-s0/results.json: 7008e8c0a0e1450692cdafaf9664a723 8848 remade
        information/mappo-pinger-sectors-3mps-s0/table.md: cf8a85af4dc22424b139a9aac809c3c8 300 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-pinger-sectors-3-s1 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-3-s1 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-3mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-sectors-3mps-s1/detection_curves.json: c22b050875607493b3542ed7b14f3548 11274 remade
        information/mappo-pinger-sectors-3mps-s1/detection_curves.png: 356e725224fbd57e110d980d156a8b7f 50967 remade
        information/mappo-pinger-sectors-3mps-s1/episodes.csv: 8a2454b8a6dca09a9719921fb98ab6d3 65803 remade
        information/mappo-pinger-sectors-3mps-s1/results.json: e127dbeeeb9c9094c4c91876c3399801 8842 remade
        information/mappo-pinger-sectors-3mps-s1/table.md: b954f0b7bd76fe86b7cc9261ad8a1031 300 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-pinger-sectors-3-s2 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-3-s2 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-3mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-sectors-3mps-s2/detection_curves.json: a876ccd342eaa7ddc320ba026223eec5 10948 remade
        information/mappo-pinger-sectors-3mps-s2/detection_curves.png: 23da01a173c721ab31247e2eb7a7ee90 51379 remade
        information/mappo-pinger-sectors-3mps-s2/episodes.csv: f8e4c206c4d2aeb12c69cb133aaf4322 65794 remade
        information/mappo-pinger-sectors-3mps-s2/results.json: 69ed9361848e8ca7a63a05ea0eb0fb2e 8516 remade
        information/mappo-pinger-sectors-3mps-s2/table.md: 86b5adefd60cc8f67c9b753c4a7c36a9 300 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 3 --num-envs 1024 --episodes 400000 --seed 0 --run-dir runs/mappo-pinger-sectors-long-3-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=50000 --train-set checkpoint_every=10000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-long-3-s0 --scenario pinger --target-speed 3 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-long-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        information/mappo-pinger-sectors-long-3mps-s0/detection_curves.json: f997c8bd76f1064b902a665c828f3aa7 11281 remade
        information/mappo-pinger-sectors-long-3mps-s0/detection_curves.png: 1a0c7cf32711a49f8ff59369a5e3a2f5 51458 remade
        information/mappo-pinger-sectors-long-3mps-s0/episodes.csv: ac53e481b881d77f9140a456a7004bbb 70798 remade
        information/mappo-pinger-sectors-long-3mps-s0/results.json: 5e9f2dcb2c55383dcc88b0de448ab7cc 8861 remade
        information/mappo-pinger-sectors-long-3mps-s0/table.md: 34b15b1fd845d195b74f928dddfca29e 305 remade
  information-pinger:
    regenerated_at:
      commit: 74bfe4d
      date: '2026-12-21'
      command: python -m studies.regenerate information-pinger --update
    steps:
    - command: python -m studies.information --worlds pinger --episodes 1000 --seed 7 --ablations --out docs/results/information/pinger.json
      files:
        information/pinger.json: 605174f86dbee199c5a547d7790e5b4d 7951 git
  information-pinger-2mps:
    regenerated_at:
      commit: bdf2fd4
      date: '2026-12-21'
      command: python -m studies.regenerate information-pinger-2mps --update --train
    steps:
    - command: matsmi evaluate --scenario pinger --target-speed 2 --policy optimized --episodes 1000 --seed 7 --out docs/results/information/pinger-2mps-optimized
      files:
        information/pinger-2mps-optimized/detection_curves.json: 7eb28ad13f1a27f42597e361c54ebe6d 11252 remade
        information/pinger-2mps-optimized/detection_curves.png: b1a8b6539b5f599756332446007043e1 49057 remade
        information/pinger-2mps-optimized/episodes.csv: 0d2cbd14afab5f1dc10eff424bc71898 42836 remade
        information/pinger-2mps-optimized/results.json: 36df585b187ed4d6e8734ef4837bd9ae 8707 remade
        information/pinger-2mps-optimized/table.md: 1aa969c1c2326751df7f2422a1a76ce2 276 remade
    - command: matsmi evaluate --scenario pinger --target-speed 2 --policy replan --episodes 1000 --seed 7 --out docs/results/information/pinger-2mps-replan
      files:
        information/pinger-2mps-replan/detection_curves.json: 65b45b3ac1e17be1d1c93e7a43560be7 11245 remade
        information/pinger-2mps-replan/detection_curves.png: f3313cab7af1621979375d5d2dbca24f 49780 remade
        information/pinger-2mps-replan/episodes.csv: 84c9f999e9af3382aab524f53bc5d668 38112 remade
        information/pinger-2mps-replan/results.json: 14a72d56ba19c5f6c515fbedab8e705b 8668 remade
        information/pinger-2mps-replan/table.md: 25df232c671c85a5285a9c8bac63af37 273 remade
    - command: matsmi train --algo mappo --scenario pinger --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-pinger-sectors-2-s0 --set reward=belief --set observe_step_fraction=true
        --set observe_belief=true --train-set hidden=128 --train-set init_action_std=0.2 --train-set eval_every=10000 --train-set checkpoint_every=2000 --set observe_belief_sectors=true --train-set warm_start=replan
        && matsmi evaluate --policy runs/mappo-pinger-sectors-2-s0 --scenario pinger --target-speed 2 --episodes 1000 --seed 7 --out docs/results/information/mappo-pinger-sectors-2mps-s0
      files:
        information/mappo-pinger-sectors-2mps-s0/detection_curves.json: 4a3cebe074b8e07d71f8fa6f1eace8b4 11276 remade
        information/mappo-pinger-sectors-2mps-s0/detection_curves.png: fadd63ceb2a883894c8d0d3f06fa02d3 51824 remade
        information/mappo-pinger-sectors-2mps-s0/episodes.csv: 604ffc7795aad293c786d373423af5ad 65103 remade
        information/mappo-pinger-sectors-2mps-s0/results.json: 9c7ace6cd30b40cf9f175798c8526372 8884 remade
        information/mappo-pinger-sectors-2mps-s0/table.md: e4a0becd9eff18d0eba028e606a8bb01 300 remade
  mappo:
    recorded_at:
      commit: '7234622'
      date: '2026-12-20'
      command: python -m studies.regenerate mappo --record-as-is 'needs training' (nothing rerun)
    steps:
    - command: matsmi train --algo mappo --target-speed 1 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-warm-1-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-1-s0 --target-speed 1
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-1mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-warm-1mps-s0/episodes.csv: 0ad9041f04df82eedc432a16b8361380 57007 remade
        mappo-warm-1mps-s0/results.json: 376bc29b69e8167122517ccfdf37e32d 8289 git
        mappo-warm-1mps-s0/table.md: 5557f0dbc12d018a823fff2c4968f996 291 git
    - command: matsmi train --algo mappo --target-speed 1 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-warm-1-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-1-s1 --target-speed 1
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-1mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-warm-1mps-s1/episodes.csv: 7b7c7942eaf87fa36b02fa0c75cc50ca 59924 remade
        mappo-warm-1mps-s1/results.json: be38ff8878b87579f7b2399954b2da0e 8474 git
        mappo-warm-1mps-s1/table.md: 729b70a857d7f0f2650e6199ae1470df 294 git
    - command: matsmi train --algo mappo --target-speed 1 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-warm-1-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-1-s2 --target-speed 1
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-1mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-warm-1mps-s2/episodes.csv: 718946a36e54003e5bf8788ba75f8db4 60029 remade
        mappo-warm-1mps-s2/results.json: 8751e09d239738c2d5453226e629f3bb 8424 git
        mappo-warm-1mps-s2/table.md: b4c7aecfd46cc38159e20ce22d4ec13a 294 git
    - command: matsmi train --algo mappo --target-speed 2 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-warm-2-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-2-s0 --target-speed 2
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-2mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-warm-2mps-s0/episodes.csv: 7425b4a2efeae2b50023e34b4419ad14 60862 remade
        mappo-warm-2mps-s0/results.json: 796ea6fc98375b19a81d966401098292 8459 git
        mappo-warm-2mps-s0/table.md: 794ffa0cd9d52689937e196fe8c926ce 294 git
    - command: matsmi train --algo mappo --target-speed 2 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-warm-2-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-2-s1 --target-speed 2
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-2mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-warm-2mps-s1/episodes.csv: fdc990302cc8bf335595d71518f69c0b 60922 remade
        mappo-warm-2mps-s1/results.json: ed183830fc403f2bdcdb71bf8b3ee0d5 8216 git
        mappo-warm-2mps-s1/table.md: f3eec57afbf7a9501b71337da25903d1 294 git
    - command: matsmi train --algo mappo --target-speed 2 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-warm-2-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-2-s2 --target-speed 2
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-2mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-warm-2mps-s2/episodes.csv: 568bacdb9ecd3fee463c2f645afefd34 60930 remade
        mappo-warm-2mps-s2/results.json: dbe0cbb8a46e2510bc8f3c36dd6a7079 8453 git
        mappo-warm-2mps-s2/table.md: 7a7a4e64f18dc00ec7cb445b55b07c80 294 git
    - command: matsmi train --algo mappo --target-speed 3 --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-warm-3-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-3-s0 --target-speed 3
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-3mps-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-warm-3mps-s0/episodes.csv: 5ca7ebc0d8330a7064a3ca41dcfa1570 61295 remade
        mappo-warm-3mps-s0/results.json: f0f039f82aeb7de7bee43373ba04421d 8419 git
        mappo-warm-3mps-s0/table.md: 3d5f2cb34cf7083f51a9611f1d6d7e36 294 git
    - command: matsmi train --algo mappo --target-speed 3 --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-warm-3-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-3-s1 --target-speed 3
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-3mps-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-warm-3mps-s1/episodes.csv: 0d0d88da297bb9b4782a647e68acec86 61274 remade
        mappo-warm-3mps-s1/results.json: a1286eb3de2d9724aa88e849ec38d474 8466 git
        mappo-warm-3mps-s1/table.md: aff865fea0072e07fc6cd096dab43c69 294 git
    - command: matsmi train --algo mappo --target-speed 3 --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-warm-3-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-warm-3-s2 --target-speed 3
        --episodes 1000 --seed 0 --out docs/results/mappo-warm-3mps-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-warm-3mps-s2/episodes.csv: 2c17ed44185261753e7e446286c4cf18 61286 remade
        mappo-warm-3mps-s2/results.json: df15cd43b86561e646c780af7b918669 8459 git
        mappo-warm-3mps-s2/table.md: 860f0e8bbae4a7e9e977e12c3e06e0d6 294 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --episodes 2000) --run-dir runs/abl-bc-only && matsmi evaluate --policy runs/abl-bc-only --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/bc-only
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/bc-only/episodes.csv: 906cc05c614f0a20401efb052a7d6c9d 52001 remade
        mappo-ablations/bc-only/results.json: c39057e2bdfd8a043b926bb52709859f 8435 git
        mappo-ablations/bc-only/table.md: 1c9608232e533771c3dcb464508d43b5 286 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set warm_start=none) --run-dir runs/abl-no-warm && matsmi evaluate --policy runs/abl-no-warm --target-speed 1 --episodes 1000 --seed
        0 --out docs/results/mappo-ablations/no-warm
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/no-warm/episodes.csv: c2e1daf6d157349ad75bdc56c0e2e6c6 53028 remade
        mappo-ablations/no-warm/results.json: 2e14d737efd7ee9166b2b2add7ec336a 8440 git
        mappo-ablations/no-warm/table.md: 78b7d217cc1e7dfc29037881eb44865f 286 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set warm_start=none --set observe_step_fraction=false) --run-dir runs/abl-no-step-fraction && matsmi evaluate --policy runs/abl-no-step-fraction
        --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/no-step-fraction
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/no-step-fraction/episodes.csv: 7861770b5ba5b0e51ab5257252ce3234 62114 remade
        mappo-ablations/no-step-fraction/results.json: 292dd81766969386bafc22e7cd8c047e 8424 git
        mappo-ablations/no-step-fraction/table.md: 42b757a7d71ce0b90e1c0699c55aedcf 295 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set warm_start=spiral) --run-dir runs/abl-warm-spiral && matsmi evaluate --policy runs/abl-warm-spiral --target-speed 1 --episodes
        1000 --seed 0 --out docs/results/mappo-ablations/warm-spiral
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/warm-spiral/episodes.csv: 12a71712138fb8a0fec8cd2039664f48 54151 remade
        mappo-ablations/warm-spiral/results.json: bf1e39b5e866ab86423fd2de40640db1 8328 git
        mappo-ablations/warm-spiral/table.md: 507eb76c979b06756af430c1b3d259fb 288 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --set reward=paper) --run-dir runs/abl-paper-reward && matsmi evaluate --policy runs/abl-paper-reward --target-speed 1 --episodes 1000 --seed
        0 --out docs/results/mappo-ablations/paper-reward
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/paper-reward/episodes.csv: bcdf283bebc6610e4239d088839173e6 56962 remade
        mappo-ablations/paper-reward/results.json: 692a47f5abca15c6930f291b2f85fcbd 8458 git
        mappo-ablations/paper-reward/table.md: f6d2891a39ba1b91444967ed2cb049c5 291 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --train-set ppo_gamma=0.95) --run-dir runs/abl-gamma-0.95 && matsmi evaluate --policy runs/abl-gamma-0.95 --target-speed 1 --episodes 1000
        --seed 0 --out docs/results/mappo-ablations/gamma-0.95
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/gamma-0.95/episodes.csv: 32f39049923fd05312d1ca753493bb21 54929 remade
        mappo-ablations/gamma-0.95/results.json: cace382d750367a245514a86a2c5e242 8454 git
        mappo-ablations/gamma-0.95/table.md: 6a595b0f90192f626e72ec89bdfd0cda 289 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --algo ippo) --run-dir runs/abl-ippo && matsmi evaluate --policy runs/abl-ippo --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/ippo
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/ippo/episodes.csv: 99d4ad9f4800b43652b6360dd1f62ae9 47893 remade
        mappo-ablations/ippo/results.json: 24c624b8fc7b803e68be4f3a5750df41 8439 git
        mappo-ablations/ippo/table.md: d9d3d8adf1b163756e1b0f1d0677b069 282 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --algo ippo --seed 1) --run-dir runs/abl-ippo-s1 && matsmi evaluate --policy runs/abl-ippo-s1 --target-speed 1 --episodes 1000 --seed 0 --out
        docs/results/mappo-ablations/ippo-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/ippo-s1/detection_curves.json: d53269e16b37f7431827c4513dd7acc5 11228 remade
        mappo-ablations/ippo-s1/detection_curves.png: b2e33596d4e1197a50df15bfb8704ff6 49623 remade
        mappo-ablations/ippo-s1/episodes.csv: 75867a7858cae122249a27f37824df87 50885 remade
        mappo-ablations/ippo-s1/results.json: 727c97ef99c6f94e2b569d3b48fd29e1 8606 git
        mappo-ablations/ippo-s1/table.md: 7fc0b923e4829b17289c546c19955eaf 285 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --algo ippo --seed 2) --run-dir runs/abl-ippo-s2 && matsmi evaluate --policy runs/abl-ippo-s2 --target-speed 1 --episodes 1000 --seed 0 --out
        docs/results/mappo-ablations/ippo-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/ippo-s2/detection_curves.json: 28882e62a41c0a9d2c93f373b9ad2c75 11243 remade
        mappo-ablations/ippo-s2/detection_curves.png: c28a746627e45a8b15116c20fda411d5 50824 remade
        mappo-ablations/ippo-s2/episodes.csv: 16a1227a9cd2acd75d30f84c076abbea 51122 remade
        mappo-ablations/ippo-s2/results.json: fb99e478789df350bd9f249648cfb4c7 8631 git
        mappo-ablations/ippo-s2/table.md: c0d12a47541147942de22818fae4722c 285 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --num-envs 256) --run-dir runs/abl-envs-256 && matsmi evaluate --policy runs/abl-envs-256 --target-speed 1 --episodes 1000 --seed 0 --out
        docs/results/mappo-ablations/envs-256
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/envs-256/episodes.csv: 60f0075fea54afebc92d432b595ab9e7 53074 remade
        mappo-ablations/envs-256/results.json: 83e6fa4bcc0c83d1fd3e6a2f6db98261 8426 git
        mappo-ablations/envs-256/table.md: 7d42b02a37a0b33a13701c1ab374230f 287 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --set observe_belief=true) --run-dir runs/abl-belief-obs && matsmi evaluate --policy runs/abl-belief-obs --target-speed 1 --episodes 1000
        --seed 0 --out docs/results/mappo-ablations/belief-obs
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/belief-obs/detection_curves.json: 224afd851358fecc92dd65ca93de0ea2 11256 remade
        mappo-ablations/belief-obs/detection_curves.png: afc7365648d24a924ddae3f93763a55f 51366 remade
        mappo-ablations/belief-obs/episodes.csv: 57e6e4b32da0c9aeb41bce83bb4e5a13 55057 remade
        mappo-ablations/belief-obs/results.json: 87c56eca429095492332310c6d85cb2b 8645 git
        mappo-ablations/belief-obs/table.md: 8ad1c5a565b97f757a1bba6a9ba1e769 289 git
    - command: matsmi train (the 1 m/s seed-0 recipe above with --episodes 300000 --train-set init_action_std=0.3) --run-dir runs/abl-long-finetune-std0.3 && matsmi evaluate --policy runs/abl-long-finetune-std0.3
        --target-speed 1 --episodes 1000 --seed 0 --out docs/results/mappo-ablations/long-finetune-std0.3
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        mappo-ablations/long-finetune-std0.3/detection_curves.json: 377b86029fe187fa335ddb3718040875 11249 remade
        mappo-ablations/long-finetune-std0.3/detection_curves.png: 81af02dadbeef3e776780da5ab2a2a5f 50844 remade
        mappo-ablations/long-finetune-std0.3/episodes.csv: b20b4f80775758a79e39b51f872c334f 53975 remade
        mappo-ablations/long-finetune-std0.3/results.json: 6e2d53d2f930e958579d7a4973a89798 8627 git
        mappo-ablations/long-finetune-std0.3/table.md: aea17151799db48aa07a292562b2ea1c 288 git
    - command: python -m studies.learning_curves runs/mappo-warm-1-s0 runs/abl-no-warm runs/matsmi-1 runs/maddpg-1 --labels "MAPPO, warm start from optimized" "MAPPO, no warm start" "MATSMI (paper recipe)"
        "MADDPG (paper recipe)" --out docs/results/learning_curves_1mps.png
      regenerated: false
      why_not: needs four training runs (runs/...), and wall-clock times of this machine
      files:
        learning_curves_1mps.png: 5d979381686f933afca65cd11e824a3e 99967 git
  paper-table1:
    regenerated_at:
      commit: abac8e9
      date: '2026-12-21'
      command: python -m studies.regenerate paper-table1 --update --train
    steps:
    - command: matsmi reproduce --preset paper --out runs/paper --workers 2 && cp -r runs/paper/table1.md runs/paper/results.csv runs/paper/grid.yaml runs/paper/timings.csv runs/paper/figures docs/results/paper/
      files:
        paper/figures/detection-1mps.png: 40bca75a14b6bf293a60ce28a98ad02f 76397 remade
        paper/figures/detection-2mps.png: 3cb1a09094a6738ad4c3ba2943102e23 67005 remade
        paper/figures/detection-3mps.png: 5e821023f792096974cbd9121808b78a 64278 remade
        paper/figures/learning-1mps/fig3_learning_curves.png: 2d5720e1544bcac3f5dde41c730b6409 177004 remade
        paper/figures/learning-1mps/fig4_matsmi_vs_maddpg.png: fb9e7f8156433392a0feb62535d6aa74 126088 git
        paper/figures/learning-2mps/fig3_learning_curves.png: 2e866650953e6fac8755b24a77c050f4 188675 remade
        paper/figures/learning-2mps/fig4_matsmi_vs_maddpg.png: 91cf09f46371572bc163bb7392419f04 134334 remade
        paper/figures/learning-3mps/fig3_learning_curves.png: 859cffd211d16fa3d2fc053e0adb2cec 181059 remade
        paper/figures/learning-3mps/fig4_matsmi_vs_maddpg.png: a5ee1c74b36e68581c860ae69b1607a7 131496 remade
        paper/figures/paths-1mps-bayes.png: c801cf371e3e2a7c40800a309880e24e 38404 remade
        paper/figures/paths-1mps-maddpg.png: 8cd5dbac4aef65614479ff37f9a16f79 79752 remade
        paper/figures/paths-1mps-matsmi.png: 559c4122addae5a6e472bcdb6155fe22 90333 git
        paper/figures/paths-1mps-optimized.png: d8feb6f2c668cf35a6270a9686c79e10 34183 remade
        paper/figures/paths-1mps-random.png: 46473990cbbbf272d09e936195b7d8d3 186259 remade
        paper/figures/paths-1mps-spiral.png: 691c800085c1dd20b19d7f98579fc14e 48811 remade
        paper/figures/paths-1mps-sweep.png: 06b6251f0908d8f12125897cecbab4ee 39926 remade
        paper/figures/paths-2mps-bayes.png: ee36b85aab29f2ec9ec4f8123775275c 51722 remade
        paper/figures/paths-2mps-maddpg.png: 4089f31d600299fc15ba88fee92d0b4a 45137 remade
        paper/figures/paths-2mps-matsmi.png: 472489edb492931d428c2613f31fbea0 44368 remade
        paper/figures/paths-2mps-optimized.png: 2f10ac11fb5b5bd9cda1ac2b9372f221 37100 remade
        paper/figures/paths-2mps-random.png: afcbbbed59fceb0aaf493151685ba1ca 53603 remade
        paper/figures/paths-2mps-spiral.png: 2e9df479d9ac1545ed514c33b3e50f3a 35741 remade
        paper/figures/paths-2mps-sweep.png: b0fbda73c88e25833ba5702ceaf50ce9 37414 remade
        paper/figures/paths-3mps-bayes.png: aca8a3401a03e663fe55eb33378d3e91 42458 remade
        paper/figures/paths-3mps-maddpg.png: 4571abac0e8dbc10db05c563bae62717 59802 remade
        paper/figures/paths-3mps-matsmi.png: 79a20c299340885ae6f2ecd8fa9fa602 46469 remade
        paper/figures/paths-3mps-optimized.png: ec8ea2816ebe2efc903b58ee5551247a 35094 remade
        paper/figures/paths-3mps-random.png: 985d175366e6d01859376d7ad47b5705 46895 remade
        paper/figures/paths-3mps-spiral.png: fd6ed232d9b4428dcaddf540e50f1db0 35555 remade
        paper/figures/paths-3mps-sweep.png: 9f6e2f1e69f6118205f553d82a34e1f8 33056 remade
        paper/grid.yaml: e8130abdf93cb3f14112e3260034187f 358 git
        paper/results.csv: 2965c822928f8efebb6777928b39dd0c 15393 git
        paper/table1.md: 346cad1676682db7b26ba84c685d86d3 6660 git
        paper/timings.csv: 06baeb0038b197613dc84d54d2a57db8 829 git
  planners:
    regenerated_at:
      commit: 735ecf0
      date: '2026-12-20'
      command: python -m studies.regenerate planners --update
    steps:
    - command: matsmi evaluate --policy all --target-speed 1 --episodes 1000 --seed 0 --out docs/results/plans-1mps
      files:
        plans-1mps/detection_curves.json: a0e0b3ae8e9afbe16b709de3bde19a93 41406 remade
        plans-1mps/detection_curves.png: 37b0668e0e29a6ec016f7c5638f43fb5 90476 git
        plans-1mps/episodes.csv: 2a24b1f53b0396c226106dc4d89c5c7b 519358 remade
        plans-1mps/results.json: ecf578479c7fc4a4eeb36b42507274a5 82505 remade
        plans-1mps/table.md: 193dca3ae30eaab374d88ae91bd08f72 1272 git
    - command: matsmi evaluate --policy all --target-speed 2 --episodes 1000 --seed 0 --out docs/results/plans-2mps
      files:
        plans-2mps/detection_curves.json: ddb05b8521a7f732159ddd585d3b2db9 41813 remade
        plans-2mps/detection_curves.png: c64ef54590af04eb2d4bd8f31a600d9d 77721 git
        plans-2mps/episodes.csv: 60654ee3296f885bbce19095109e706c 528584 remade
        plans-2mps/results.json: 37467abe410123a51089be9f65041be8 82923 remade
        plans-2mps/table.md: 8bb38910e79ae37ff95c597af72a2da5 1273 git
    - command: matsmi evaluate --policy all --target-speed 3 --episodes 1000 --seed 0 --out docs/results/plans-3mps
      files:
        plans-3mps/detection_curves.json: 6d98c63aa4dc680bd5cfd48e768327a7 41218 remade
        plans-3mps/detection_curves.png: d0d0fd7fa1d85dda22776a5f467580d3 73963 git
        plans-3mps/episodes.csv: ce5ebac05e4d77efa4db61a8d2968464 533131 remade
        plans-3mps/results.json: 55035a0f37138377b9e8a5e2be231be4 82325 remade
        plans-3mps/table.md: f108a9fcb335ccbe2e7d7f2df1dde326 1274 git
  plans:
    regenerated_at:
      commit: c3706ab
      date: '2026-12-21'
      command: python -m studies.regenerate plans --update
    steps:
    - command: matsmi plan --target-speed 1 --out docs/results/plans/plan-1mps.json
      files:
        plans/plan-1mps.json: 83ea4d8756ad1bc2f9a4eab5c4eb247e 15419 git
    - command: matsmi plan --target-speed 2 --out docs/results/plans/plan-2mps.json
      files:
        plans/plan-2mps.json: 0b89697a5f18394fab3171d8fba7fb71 14965 git
    - command: matsmi plan --target-speed 3 --out docs/results/plans/plan-3mps.json
      files:
        plans/plan-3mps.json: 4dbe7b5a07ff3d59cedae7881adc5c66 13940 git
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/plans/plan-file-1mps.json
      files:
        plans/plan-file-1mps.json: 7aa3cfed100dc8ccd54cde7af5a9805e 6998 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/plans/plan-file-2mps.json
      files:
        plans/plan-file-2mps.json: 128de88c15e1594849dde36cfac55171 6987 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/plans/plan-file-3mps.json
      files:
        plans/plan-file-3mps.json: 86be25cf6e2fd84aeddfd75bc3177d7d 6666 remade
    - command: matsmi evaluate --policy spiral --target-speed 1 --episodes 20000 --seed 0 --out docs/results/plans20k-1mps-spiral
      files:
        plans20k-1mps-spiral/detection_curves.json: f3c87c9619733a2d0a6021337404c9b9 11810 remade
        plans20k-1mps-spiral/detection_curves.png: 4d2dc0f6297bfdfbbd1477ee4354777b 50150 remade
        plans20k-1mps-spiral/episodes.csv: 903bb4233102637ea9a467018979882a 809227 remade
        plans20k-1mps-spiral/results.json: 620a0a5b296e2e4224e54fd6d1f09876 9164 remade
        plans20k-1mps-spiral/table.md: a09abdc3654427c49be4e87292fef8b1 300 git
    - command: matsmi evaluate --policy optimized --target-speed 1 --episodes 20000 --seed 0 --out docs/results/plans20k-1mps-optimized
      files:
        plans20k-1mps-optimized/detection_curves.json: 6e8e3a60ebece86f037c743a41072b76 11844 remade
        plans20k-1mps-optimized/detection_curves.png: 7eb8f10ed7be7f7959be83e20d32b3a3 50775 remade
        plans20k-1mps-optimized/episodes.csv: 8d1a0f78b84cfdf0ccb178f2eec686ba 866819 remade
        plans20k-1mps-optimized/results.json: cbdd22d6ed745a759e32b7687d4e0f3d 9207 remade
        plans20k-1mps-optimized/table.md: f47f8019090c73fda0aaa9bef6ed1385 277 git
    - command: matsmi evaluate --policy spiral --target-speed 2 --episodes 20000 --seed 0 --out docs/results/plans20k-2mps-spiral
      files:
        plans20k-2mps-spiral/detection_curves.json: 94f82e223fb2a790e680406105dc29bd 11758 remade
        plans20k-2mps-spiral/detection_curves.png: 77ce0ed6a23133393f2b8db630ba199d 49042 remade
        plans20k-2mps-spiral/episodes.csv: bca293ee9e3f53e26131d40c7bcff94d 828511 remade
        plans20k-2mps-spiral/results.json: ccccf3eee29a065c53eba2a2ee29ba7c 9113 remade
        plans20k-2mps-spiral/table.md: c90f5a680fa5b20f0bdf90484acdab5c 300 git
    - command: matsmi evaluate --policy optimized --target-speed 2 --episodes 20000 --seed 0 --out docs/results/plans20k-2mps-optimized
      files:
        plans20k-2mps-optimized/detection_curves.json: eb1576a8b2f994c2bcae88d73d8a033d 11914 remade
        plans20k-2mps-optimized/detection_curves.png: 1bb2ea7c95867d05972f38e5eab0269f 48913 remade
        plans20k-2mps-optimized/episodes.csv: 36b5735a9be7f5f7be67c993733cdeef 886390 remade
        plans20k-2mps-optimized/results.json: 8cea3c0d9884d918234eda89680ff2a4 9299 remade
        plans20k-2mps-optimized/table.md: 2bd69f261d3f03dcb9b681833adb5cca 277 git
    - command: matsmi evaluate --policy spiral --target-speed 3 --episodes 20000 --seed 0 --out docs/results/plans20k-3mps-spiral
      files:
        plans20k-3mps-spiral/detection_curves.json: 308a99cd36ec3eca5a28ad5df17ede04 11753 remade
        plans20k-3mps-spiral/detection_curves.png: b062a892afe94dd5e06fe3b5201831e8 48310 remade
        plans20k-3mps-spiral/episodes.csv: 163d6035d7769ee85e88812e671aa0fc 838128 remade
        plans20k-3mps-spiral/results.json: 9cbce82375c7d378f8a129b58bb2554b 9121 remade
        plans20k-3mps-spiral/table.md: 2d7120e1a90bc08f9fcd2dea95081576 300 git
    - command: matsmi evaluate --policy optimized --target-speed 3 --episodes 20000 --seed 0 --out docs/results/plans20k-3mps-optimized
      files:
        plans20k-3mps-optimized/detection_curves.json: 32e7edb2cd64988de6a936c060056609 11955 remade
        plans20k-3mps-optimized/detection_curves.png: a493afaed557a9d436f4684c58ad6436 48270 remade
        plans20k-3mps-optimized/episodes.csv: ef495561a29c4a894e32e8572c8b9f63 895568 remade
        plans20k-3mps-optimized/results.json: 421ec6dea582075d1825fa87f25b09c0 9315 remade
        plans20k-3mps-optimized/table.md: 169ad9aee5c35fec43b1facf83926d61 277 git
    - command: python -m studies.plan_results figures docs/results/plans/plan-1mps.json docs/results/plans/plan-2mps.json docs/results/plans/plan-3mps.json --evals docs/results/plans-1mps docs/results/plans-2mps
        docs/results/plans-3mps --out docs/results/plans
      files:
        plans/plan_pod_curves.png: 0cb61ecf23d05f3ecede6b8489976a5c 23309 git
        plans/plan_routes.png: 3258a6c7a8e2d703695623d3caafc8c7 35077 git
  transfer:
    regenerated_at:
      commit: ff725c9
      date: '2026-12-20'
      command: python -m studies.regenerate transfer --update
    steps:
    - command: matsmi plan --target-speed 1 --set drift=synthetic --out docs/results/plans/plan-synthetic-1mps.json
      files:
        plans/plan-synthetic-1mps.json: d28933e89baa9706c5169200f5bb21bc 14840 git
    - command: matsmi plan --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --out docs/results/plans/plan-field-1mps.json
      files:
        plans/plan-field-1mps.json: d43fb556eae8cf2f540fd38c6ec4819b 147395 remade
    - command: python -m studies.advected_tracks src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --out docs/results/plans/advected-maracoos.csv
      files:
        plans/advected-maracoos.csv: 8e128000cd8d79ef6e1ef638d6a7603e 8538765 remade
    - command: matsmi plan --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --out docs/results/plans/plan-advected-1mps.json
      files:
        plans/plan-advected-1mps.json: f4f7efdc55ae9b5b7f2ee705c337c9d4 13436 git
    - command: matsmi evaluate --policy spiral --target-speed 1 --set drift=synthetic --episodes 1000 --seed 0 --json docs/results/plans/transfer-synthetic-spiral.json
      files:
        plans/transfer-synthetic-spiral.json: b4d8f8b9db807f8063d4c47bc87de2cb 6628 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --set drift=synthetic --episodes 1000 --seed 0 --json docs/results/plans/transfer-synthetic-plan-1mps.json
      files:
        plans/transfer-synthetic-plan-1mps.json: 4f16dc77a5ebb99030619046fbdfed01 6990 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-synthetic-1mps.json --target-speed 1 --set drift=synthetic --episodes 1000 --seed 0 --json docs/results/plans/transfer-synthetic-plan-synthetic-1mps.json
      files:
        plans/transfer-synthetic-plan-synthetic-1mps.json: a098a13a594dfe2924a1fe961ae898ba 6982 remade
    - command: matsmi evaluate --policy spiral --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --episodes 1000 --seed 0 --json docs/results/plans/transfer-field-spiral.json
      files:
        plans/transfer-field-spiral.json: 1f4f68eec8e9eedda3d667dbfce938a1 6855 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --episodes 1000
        --seed 0 --json docs/results/plans/transfer-field-plan-1mps.json
      files:
        plans/transfer-field-plan-1mps.json: 2ad95b5b0cb3031da029a0ecd33c7627 6980 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-field-1mps.json --target-speed 1 --set drift=field --set field_path=src/matsmi/data/maracoos_hfradar_currents_2022-02-21T1200.nc --episodes
        1000 --seed 0 --json docs/results/plans/transfer-field-plan-field-1mps.json
      files:
        plans/transfer-field-plan-field-1mps.json: af1bccc6bc6cbdfec9672ce977a76b29 7013 remade
    - command: matsmi evaluate --policy spiral --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --episodes 1000 --seed 0 --json docs/results/plans/transfer-advected-spiral.json
      files:
        plans/transfer-advected-spiral.json: 6bf260cb83d37b3cf651af52c3f67199 6838 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --episodes 1000 --seed 0 --json docs/results/plans/transfer-advected-plan-1mps.json
      files:
        plans/transfer-advected-plan-1mps.json: 3290b64a15075949ca13cd011eafd843 6797 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-advected-1mps.json --target-speed 1 --tracks docs/results/plans/advected-maracoos.csv --episodes 1000 --seed 0 --json docs/results/plans/transfer-advected-plan-advected-1mps.json
      files:
        plans/transfer-advected-plan-advected-1mps.json: b0709db0dde985d09ea317bc3c637ed3 7045 remade
  varying:
    regenerated_at:
      commit: c3706ab
      date: '2026-12-21'
      command: python -m studies.regenerate varying --update
    steps:
    - command: matsmi plan --scenario varying --out docs/results/varying/plan-mixture.json
      files:
        varying/plan-mixture.json: 53364c396c40cc71efb16776c83341b5 14840 git
    - command: matsmi evaluate --policy all --scenario varying --episodes 1000 --seed 0 --out docs/results/varying/all-1000
      files:
        varying/all-1000/detection_curves.json: b9511248e4e2b300add432d03c63123c 36073 remade
        varying/all-1000/detection_curves.png: 3148c0a9a1b1bd4d434f3151fee9d1f6 78344 remade
        varying/all-1000/episodes.csv: e9567e5bdc62d25515c079db1614538c 427532 remade
        varying/all-1000/results.json: ddcf0b4e6bb04ec7b99e5fbdcc79f04e 69780 remade
        varying/all-1000/table.md: c50a6c3062e204a416e3cb8062e14ab1 1102 git
    - command: matsmi evaluate --policy spiral --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-spiral
      files:
        varying/e10k-spiral/detection_curves.json: 8c7c4bee0b976b0e1442966a487598e5 11621 remade
        varying/e10k-spiral/detection_curves.png: 7354b47ab857b10b27de72bddf644667 50300 remade
        varying/e10k-spiral/episodes.csv: 88a2dcca252d681d2360e3b7762c181d 407183 remade
        varying/e10k-spiral/results.json: f9dbb5f31a23928ab383bd33cd957774 9067 remade
        varying/e10k-spiral/table.md: 7ffafcdf3ba714749ed1ef9c548caf2f 278 git
    - command: matsmi evaluate --policy optimized --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-optimized
      files:
        varying/e10k-optimized/detection_curves.json: b5abe5af82d72e3672c4568fb58d9510 11626 remade
        varying/e10k-optimized/detection_curves.png: 9ec9d50c3487d38ad6ed27406f0f7f90 50768 remade
        varying/e10k-optimized/episodes.csv: ec787e0278c7038fc38a62afd7beabd9 436253 remade
        varying/e10k-optimized/results.json: 2abaf06dbe461d5ce37e83877265f25e 9094 remade
        varying/e10k-optimized/table.md: a991e64e02c863f40820fb46e804bdc3 281 git
    - command: matsmi evaluate --policy optimized-per-speed --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-optimized-per-speed
      files:
        varying/e10k-optimized-per-speed/detection_curves.json: c7dd1f6744187a10158085ef10e7a858 11636 remade
        varying/e10k-optimized-per-speed/detection_curves.png: 49f14a8bf1bb3149e651def4ed6299ca 51367 remade
        varying/e10k-optimized-per-speed/episodes.csv: 36e2ed38f137bbbef2086ca0307e30f8 536156 remade
        varying/e10k-optimized-per-speed/results.json: 44a566bbd3a5d55c631602b04b281981 9114 remade
        varying/e10k-optimized-per-speed/table.md: 1f7547c84722e898b9af44df7b278396 291 git
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-plan-2mps
      files:
        varying/e10k-plan-2mps/detection_curves.json: fbb133870ce46c04d978754836688762 11636 remade
        varying/e10k-plan-2mps/detection_curves.png: 6b33666904f0b73b921fb1484020e872 50792 remade
        varying/e10k-plan-2mps/episodes.csv: fc3ebe394ebf946f5a0d9dee8b461c04 536337 remade
        varying/e10k-plan-2mps/results.json: 6efeb90eb6117a397fddffb7755f1aa7 9266 remade
        varying/e10k-plan-2mps/table.md: cf3cf452b8d719662edfb622df02eec0 291 git
    - command: matsmi evaluate --policy spiral --scenario varying --set start_spread_m=0 --episodes 10000 --seed 0 --out docs/results/varying/e10k-no-spread-spiral
      files:
        varying/e10k-no-spread-spiral/detection_curves.json: 9e81909afd4a735a56926a3ff1cf732c 11629 remade
        varying/e10k-no-spread-spiral/detection_curves.png: 84352bca46875d23cc21ba44f6c476f1 50298 remade
        varying/e10k-no-spread-spiral/episodes.csv: f7f2c92affeec44b34f729e635ff0ac2 407312 remade
        varying/e10k-no-spread-spiral/results.json: 551728c853341f4a4933f2d14828cd0e 9083 remade
        varying/e10k-no-spread-spiral/table.md: a4618702fdee2af87641150d12e10da1 278 git
    - command: matsmi evaluate --policy optimized --scenario varying --set start_spread_m=0 --episodes 10000 --seed 0 --out docs/results/varying/e10k-no-spread-optimized
      files:
        varying/e10k-no-spread-optimized/detection_curves.json: 82e940adcd1b5c6c0b74df67c8e85a8e 11630 remade
        varying/e10k-no-spread-optimized/detection_curves.png: 4d058d9aa1b797cad5dc4c501bf9e847 50566 remade
        varying/e10k-no-spread-optimized/episodes.csv: a7923ca36862ce68fbde8695aeb67a6e 436587 remade
        varying/e10k-no-spread-optimized/results.json: 47c903c7627f0cab78a3e21d50e93661 9092 remade
        varying/e10k-no-spread-optimized/table.md: 652fdbb9a0ac0a30f9358ca0527c47a3 281 git
    - command: matsmi evaluate --policy optimized-per-speed --scenario varying --set start_spread_m=0 --episodes 10000 --seed 0 --out docs/results/varying/e10k-no-spread-optimized-per-speed
      files:
        varying/e10k-no-spread-optimized-per-speed/detection_curves.json: 47bd5d43a883fef8d822a8cf38d5e28f 11624 remade
        varying/e10k-no-spread-optimized-per-speed/detection_curves.png: 69e5749aec4c54bf2a3aa83908b0c3d5 51335 remade
        varying/e10k-no-spread-optimized-per-speed/episodes.csv: 9e11726df291b0d95cf4d935b6316c04 536246 remade
        varying/e10k-no-spread-optimized-per-speed/results.json: d5947fe15ee2463ec51effa8df3f26f0 9088 remade
        varying/e10k-no-spread-optimized-per-speed/table.md: 84b38092b28bcde5707490b851926632 291 git
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-1-1.json
      files:
        varying/cross/cross-1-1.json: 2690dc644b9a1af8b15e257ecf0af250 7000 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-1-2.json
      files:
        varying/cross/cross-1-2.json: a86667a8c033a1085c22e5979dc297a6 6809 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 1 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-1-3.json
      files:
        varying/cross/cross-1-3.json: 501d953791c3b473c34c571af9dcb8ed 6790 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-2-1.json
      files:
        varying/cross/cross-2-1.json: f4b65ce15fd5dab6c42bbea872ca67f1 6988 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-2-2.json
      files:
        varying/cross/cross-2-2.json: 6d8c4ff72b8581c7a9a1b17fd82503f8 6989 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 2 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-2-3.json
      files:
        varying/cross/cross-2-3.json: bb3c62f94345f4d6947c620ddbfacd91 6961 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-3-1.json
      files:
        varying/cross/cross-3-1.json: 570b2db603a920ac6b5537aeadcf533b 6972 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-2mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-3-2.json
      files:
        varying/cross/cross-3-2.json: 7a79b7ae18e69781a2401165d9aef5c9 6976 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 3 --episodes 1000 --seed 0 --json docs/results/varying/cross/cross-3-3.json
      files:
        varying/cross/cross-3-3.json: 0e85adf3009c987d5ab217900d236fc5 6668 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-1mps.json --target-speed 3 --episodes 10000 --seed 0 --json docs/results/varying/cross/e10k-at-3-plan-1.json
      files:
        varying/cross/e10k-at-3-plan-1.json: 448ff9d4b716e0feb19ce85b2b77c17d 7399 remade
    - command: matsmi evaluate --policy docs/results/plans/plan-3mps.json --target-speed 3 --episodes 10000 --seed 0 --json docs/results/varying/cross/e10k-at-3-plan-3.json
      files:
        varying/cross/e10k-at-3-plan-3.json: 911a834c9b14422be92f544023c4b7dc 7407 remade
    - command: matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed 0 --run-dir runs/mappo-varying-s0 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-varying-s0 --scenario varying
        --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        varying/e10k-mappo-varying-s0/detection_curves.json: 011f69103977f5b0d5079b992e2bab25 11613 remade
        varying/e10k-mappo-varying-s0/detection_curves.png: fd3dceb5e08847c978c5360786034a87 51569 remade
        varying/e10k-mappo-varying-s0/episodes.csv: 295d645a265237a248bdd7691fb1e09f 586396 remade
        varying/e10k-mappo-varying-s0/results.json: 243784e2a4d8a3c3bbc8f92d4064c3a6 9102 git
        varying/e10k-mappo-varying-s0/table.md: 0a5cd220b279f14ffbdf7d89442fa527 296 git
    - command: matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed 1 --run-dir runs/mappo-varying-s1 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-varying-s1 --scenario varying
        --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-s1
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        varying/e10k-mappo-varying-s1/detection_curves.json: 6084951527de73aaef5db81a633d4938 11646 remade
        varying/e10k-mappo-varying-s1/detection_curves.png: 1bad8caef78097f7076085a9a3310214 51556 remade
        varying/e10k-mappo-varying-s1/episodes.csv: c5390743aedfdc34cbaad4c191495943 586677 remade
        varying/e10k-mappo-varying-s1/results.json: a894d1c0c88b8f431ccbb74502ec5acf 9151 git
        varying/e10k-mappo-varying-s1/table.md: 55d66d7b994a103875392ab262876b7e 296 git
    - command: matsmi train --algo mappo --scenario varying --num-envs 1024 --episodes 50000 --seed 2 --run-dir runs/mappo-varying-s2 --set reward=belief --set observe_step_fraction=true --train-set hidden=128
        --train-set init_action_std=0.2 --train-set warm_start=optimized --train-set eval_every=10000 --train-set checkpoint_every=2000 && matsmi evaluate --policy runs/mappo-varying-s2 --scenario varying
        --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-s2
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        varying/e10k-mappo-varying-s2/detection_curves.json: 456ea42c0b3711f33a05f61096c4624c 11656 remade
        varying/e10k-mappo-varying-s2/detection_curves.png: f9a973bdd623559c588cf46c18cc96cc 51620 remade
        varying/e10k-mappo-varying-s2/episodes.csv: e696f8ca0b8fe7fda1f602ecd7073b1f 586582 remade
        varying/e10k-mappo-varying-s2/results.json: d688df407f932282d3c42ae25ab5ab7e 9164 git
        varying/e10k-mappo-varying-s2/table.md: 39762793c6e659c1cc570387f1e260de 296 git
    - command: matsmi train ... --train-set warm_rounds=6 --train-set warm_epochs=20 --seed 0 --run-dir runs/mappo-varying-long-clone-s0 (the recipe above, one change) && matsmi evaluate --policy runs/mappo-varying-long-clone-s0
        --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-long-clone-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        varying/e10k-mappo-varying-long-clone-s0/detection_curves.json: dc84b55e180d1a73219be1be724fb88b 11655 remade
        varying/e10k-mappo-varying-long-clone-s0/detection_curves.png: b5d3a07a2a8d5702ba60ae79f31e4424 52268 remade
        varying/e10k-mappo-varying-long-clone-s0/episodes.csv: da628b9408cd3051b268dda54cc4dca8 696523 remade
        varying/e10k-mappo-varying-long-clone-s0/results.json: 37f77b04b8e166692225b00e031d2a7e 9159 git
        varying/e10k-mappo-varying-long-clone-s0/table.md: 850ccbeaabfc9eaf874992f828de2ade 307 git
    - command: matsmi train ... --set observe_start=true --train-set warm_epochs=10 --seed 0 --run-dir runs/mappo-varying-start-s0 (the recipe above, one change) && matsmi evaluate --policy runs/mappo-varying-start-s0
        --scenario varying --episodes 10000 --seed 0 --out docs/results/varying/e10k-mappo-varying-start-s0
      regenerated: false
      why_not: needs a training run per policy (matsmi train, minutes to an hour each); not rerun by this command
      files:
        varying/e10k-mappo-varying-start-s0/detection_curves.json: 34b77591520583324b6ce3c8a72505f3 11643 remade
        varying/e10k-mappo-varying-start-s0/detection_curves.png: f1771b4a1d8c44191ca7eef2577a4fba 51976 remade
        varying/e10k-mappo-varying-start-s0/episodes.csv: 09af978f97798829cc0aabb7112cf24d 646777 remade
        varying/e10k-mappo-varying-start-s0/results.json: a1e59059894667dbc477a1d086b616ae 9144 git
        varying/e10k-mappo-varying-start-s0/table.md: 860e6375dd9635fa9b05bd8285c422e6 302 git
