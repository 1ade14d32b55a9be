% Peer of bioaware-bench's impedance/decoupled_observer_step: the same decoupled impedance
% observer (thesis (3.25)-(3.30), `improved` configuration of models/vsa/awas.yaml) in Octave.
% Savitzky-Golay derivatives, RLS stiffness with the six AwAS terms, EKF on (3.26) with the
% trapezoidal-input discrete model and the Joseph-form update, Sigma from the torque sensor.
%
% octave -q decoupled_observer.m LOG.csv T HALF_WINDOW DEGREE LAMBDA P0 Q1..Q4 R1 R2 P01..P04
% prints: <ns per sample> <final stiffness> <final damping> <final inertia>
args = argv();
logfile = args{1};
num = cellfun(@str2double, args(2:end));
T = num(1); h = num(2); deg = num(3); lam = num(4); p0 = num(5);
Q = diag(num(6:9)); R = diag(num(10:11)); P = diag(num(12:15));
data = dlmread(logfile, ',', 1, 0);  % t_s,q_rad,theta1_rad,theta2_rad,tau1_Nm,tau2_Nm,tau_spring_Nm,tau_ext_Nm
chan = data(:, [2 3 4 5 7 8])';     % q, th1, th2, tau1, Sigma, tau_ext
n = size(chan, 2);

% Savitzky-Golay coefficients: C(d+1, j+1) multiplies x_(k-j) for the d-th derivative at the centre.
m = 2 * h + 1;
s = (h - (0:m-1))';
A = s .^ (0:deg);
pinvA = (A' * A) \ A';
fact = [1 1 2 6];
C = zeros(4, m);
for d = 0:3
  C(d + 1, :) = fact(d + 1) * pinvA(d + 1, :) / T^d;
end

buf = zeros(6, m); head = 0; count = 0;
theta = zeros(6, 1); Prls = p0 * eye(6); K = 0;
x = zeros(4, 1); started = false; uprev = 0; hasprev = false;
I4 = eye(4);
tic;
for k = 1:n
  head = mod(head, m) + 1;
  buf(:, head) = chan(:, k);
  count = min(count + 1, m);
  if count < m
    continue;
  end
  idx = mod(head - 1 - (0:m-1), m) + 1;  % x_k, x_(k-1), ...
  D = buf(:, idx) * C';                   % 6 x 4: orders 0..3 of every channel
  qv = D(1, 1); dq = D(1, 2); th1 = D(2, 1); dth1 = D(2, 2); th2 = D(3, 1); dth2 = D(3, 2);
  if ~started
    x(1) = qv; x(2) = dq; started = true;
  end
  % RLS stiffness (3.28 improved): Sigma' = theta' * phi
  d1 = qv - th1; r1 = dq - dth1;
  phi = [r1; d1 * d1 * r1; th2 * r1; th2 * th2 * r1; d1 * dth2; th2 * d1 * dth2];
  Pphi = Prls * phi;
  g = Pphi / (lam + phi' * Pphi);
  theta = theta + g * (D(5, 2) - phi' * theta);
  Prls = (Prls - g * Pphi') / lam;
  Prls = 0.5 * (Prls + Prls');
  tr = trace(Prls);
  if tr > 6 * p0
    Prls = Prls * (6 * p0 / tr);
  end
  K = theta(1) + theta(2) * d1 * d1 + theta(3) * th2 + theta(4) * th2 * th2;
  % EKF (3.25)-(3.27 corrected)
  u = D(6, 1) - D(5, 1);
  if hasprev
    um = 0.5 * (uprev + u);
    a = x(3) * um - x(4) * x(2);
    F = [1, T - 0.5 * T * T * x(4), 0.5 * T * T * um, -0.5 * T * T * x(2);
         0, 1 - T * x(4), T * um, -T * x(2);
         0, 0, 1, 0;
         0, 0, 0, 1];
    x = [x(1) + T * x(2) + 0.5 * T * T * a; x(2) + T * a; x(3); x(4)];
    P = F * P * F' + Q;
  end
  S = P(1:2, 1:2) + R;
  G = P(:, 1:2) / S;
  x = x + G * ([qv; dq] - x(1:2));
  IKH = I4; IKH(:, 1:2) -= G;
  P = IKH * P * IKH' + G * R * G';
  P = 0.5 * (P + P');
  [~, notpd] = chol(P);
  if notpd
    [V, L] = eig(P);
    P = V * diag(max(diag(L), 1e-12 * max(1, max(abs(diag(L)))))) * V';
  end
  uprev = u; hasprev = true;
end
elapsed = toc;
if x(3) > 0
  Ihat = 1 / x(3); Nhat = x(4) / x(3);
else
  Ihat = NaN; Nhat = NaN;
end
printf('%.17g %.17g %.17g %.17g\n', elapsed / n * 1e9, K, Nhat, Ihat);
