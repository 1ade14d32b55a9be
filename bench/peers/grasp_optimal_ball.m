% Peer of bioaware-bench grasp/optimal_ball: the optimal compliant grasp (1.33)-(1.35) with
% Octave's sqp on the same problem (same start, same constraints, analytic gradients).
% Usage: grasp_optimal_ball(dir, iterations); dir holds G, J, Kf, Ktau, q_t, normals,
% params (mu, f_min), w, basis. Prints "ns_per_op <t>" and "cost <V>".
function grasp_optimal_ball(dir, iterations)
  P.G = load(fullfile(dir, "G.txt"));
  P.J = load(fullfile(dir, "J.txt"));
  P.Kf = load(fullfile(dir, "Kf.txt"));
  P.Kt = load(fullfile(dir, "Ktau.txt"));
  P.qt = load(fullfile(dir, "q_t.txt"));
  P.N = load(fullfile(dir, "normals.txt"));   % k x 3
  prm = load(fullfile(dir, "params.txt"));
  P.mu = prm(1); P.fmin = prm(2);
  P.w = load(fullfile(dir, "w.txt"));
  P.B = load(fullfile(dir, "basis.txt"));
  P.A = P.Kf * P.J;
  n = numel(P.qt);
  k = rows(P.N);
  % Start: the same least-squares balance with every f_n at f_min + 1 N.
  Nr = zeros(k, 3 * k);
  for i = 1:k, Nr(i, 3*i-2:3*i) = P.N(i, :); end
  M = [P.G * P.A; Nr * P.A];
  rhs = [-P.w; (P.fmin + 1) * ones(k, 1)];
  dq0 = pinv(M) * rhs;
  x0 = [P.qt + dq0; P.qt + dq0 + P.Kt \ (P.J' * (P.A * dq0))];
  tic;
  for it = 1:iterations
    [x, obj, info] = sqp(x0, {@(x) cost(x, P, n), @(x) cost_grad(x, P, n)}, ...
                         {@(x) eqc(x, P, n), @(x) eqc_jac(x, P, n)}, ...
                         {@(x) -inc(x, P, n), @(x) -inc_jac(x, P, n)}, [], [], 200, 1e-12);
  end
  t = toc;
  tau = P.Kt * (x(n+1:end) - x(1:n));
  printf("ns_per_op %.6f\n", t / iterations * 1e9);
  printf("cost %.17g\n", norm(tau));
  printf("info %d\n", info);
end

function v = cost(x, P, n)
  tau = P.Kt * (x(n+1:end) - x(1:n));
  v = tau' * tau;
end
function g = cost_grad(x, P, n)
  tau = P.Kt * (x(n+1:end) - x(1:n));
  gg = 2 * P.Kt' * tau;
  g = [-gg; gg];
end
function r = eqc(x, P, n)
  f = P.A * (x(1:n) - P.qt);
  r = [P.B' * (P.G * f + P.w); P.Kt * (x(n+1:end) - x(1:n)) - P.J' * f];  % (1.34)
end
function Jc = eqc_jac(x, P, n)
  r = columns(P.B);
  Jc = [P.B' * P.G * P.A, zeros(r, n); -P.Kt - P.J' * P.A, P.Kt];
end
function r = inc(x, P, n)  % <= 0 form, as in (1.35)
  f = P.A * (x(1:n) - P.qt);
  k = rows(P.N);
  r = zeros(2 * k, 1);
  for i = 1:k
    fi = f(3*i-2:3*i); ni = P.N(i, :)'; fn = ni' * fi;
    r(2*i-1) = fi' * fi - (1 + P.mu^2) * fn^2;
    r(2*i) = P.fmin - fn;
  end
end
function Jc = inc_jac(x, P, n)
  f = P.A * (x(1:n) - P.qt);
  k = rows(P.N);
  Jc = zeros(2 * k, 2 * n);
  for i = 1:k
    Ai = P.A(3*i-2:3*i, :); fi = f(3*i-2:3*i); ni = P.N(i, :)'; fn = ni' * fi;
    Jc(2*i-1, 1:n) = 2 * fi' * Ai - 2 * (1 + P.mu^2) * fn * (ni' * Ai);
    Jc(2*i, 1:n) = -(ni' * Ai);
  end
end
