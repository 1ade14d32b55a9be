% Peer of bioaware-bench grasp/quasistatic_soft: the same equations in Octave.
% (2.6) assembled, solved to (2.7) with the backslash operator, then (2.14)-(2.15).
% Usage: grasp_quasistatic_soft(dir, iterations); dir holds G, J, Kc, Omega, Ks, S, dsigma
% as ASCII matrices. Prints "ns_per_op <t>" and "dq <values>".
function grasp_quasistatic_soft(dir, iterations)
  G = load(fullfile(dir, "G.txt"));
  J = load(fullfile(dir, "J.txt"));
  Kc = load(fullfile(dir, "Kc.txt"));
  Omega = load(fullfile(dir, "Omega.txt"));
  Ks = load(fullfile(dir, "Ks.txt"));
  S = load(fullfile(dir, "S.txt"));
  dsigma = load(fullfile(dir, "dsigma.txt"));
  tic;
  for it = 1:iterations
    [dq, df, du, dtau] = solve_once(G, J, Kc, Omega, Ks, S, dsigma);
  end
  t = toc;
  printf("ns_per_op %.6f\n", t / iterations * 1e9);
  printf("dq");
  printf(" %.17g", dq);
  printf("\n");
end

function [dq, df, du, dtau] = solve_once(G, J, Kc, Omega, Ks, S, dsigma)
  c = columns(G);
  nq = columns(J);
  U = zeros(nq, 6);
  % (2.6): rows (2.2), (2.4), (2.5); columns (dw, dtau, df, dq, du)
  A = [eye(6),          zeros(6, nq),  G,            zeros(6, nq),  zeros(6, 6);
       zeros(nq, 6),    eye(nq),       -J',          -Omega,        -U;
       zeros(c, 6),     zeros(c, nq),  eye(c),       -Kc * J,       Kc * G'];
  A_dep = [A(:, 7:6+nq+c), A(:, end-5:end)];
  A_free = [A(:, 1:6), A(:, 7+nq+c:6+nq+c+nq)];
  X = -(A_dep \ A_free);  % (2.7)
  Q_tau = X(1:nq, 7:end);
  Q_f = X(nq+1:nq+c, 7:end);
  Q_u = X(nq+c+1:end, 7:end);
  dq = (Ks + Q_tau) \ (Ks * S * dsigma);  % (2.14)
  df = Q_f * dq;                          % (2.15)
  du = Q_u * dq;
  dtau = Q_tau * dq;
end
