function merlin2_case(casefile, b, maxicr)
% Rerun a `tuckplot load --case` file in MERLIN2 (Liu and Paulino 2017, 2018), in Octave:
%
%   octave-cli --eval "addpath('PATH/TO/MERLIN2'); merlin2_case('case.json', 0.01, 400)"
%
% MERLIN2's GlobalK_fast_ver.m, FoldKe.m and PathAnalysis.m must be on the path (they are not
% in this repository). The model is built from the case file alone, in MERLIN2's manual
% material mode: one bar per edge with the case's triangle area rule t 2S / (P (1 - nu)),
% summed over the edge's triangles; every interior edge a hinge, with kf_per_mm on the scored
% creases and C_B D (L / t)^(1/3) / L on the others ("filipov2017"); linear bars (S = E Ex) and
% linear springs. The spring's turn is wrapped into (-pi, pi]: MERLIN2's acos angle jumps
% from 0 to 2 pi, and a folded part has hinges folded flat. Prints the linear deflection, the
% deflection at the load (load control at lambda 1 from MERLIN2's path) or the collapse load
% (the path's largest load factor), as tuckplot load --json names them.
c = jsondecode(fileread(casefile));
Node = c.nodes; Tri = c.triangles + 1;
t = c.thickness; E = c.E; nu = c.nu;
D = E*t^3/(12*(1-nu^2));
edges = containers.Map('KeyType','char','ValueType','any');
for f = 1:size(Tri,1)
  v = Tri(f,:); a = Node(v(1),:); bb = Node(v(2),:); cc = Node(v(3),:);
  S = 0.5*norm(cross(bb-a, cc-a)); P = norm(bb-a)+norm(cc-bb)+norm(a-cc);
  A = t*2*S/(P*(1-nu));
  for i = 1:3
    u = v(i); w = v(mod(i,3)+1); third = v(mod(i+1,3)+1);
    key = sprintf('%d_%d', min(u,w), max(u,w));
    if isKey(edges,key), e = edges(key); else e = struct('u',min(u,w),'w',max(u,w),'A',0,'wings',[]); end
    e.A = e.A + A; e.wings(end+1) = third; edges(key) = e;
  end
end
folds = containers.Map('KeyType','char','ValueType','logical');
fe = c.fold_edges + 1;
for i = 1:size(fe,1), folds(sprintf('%d_%d', min(fe(i,:)), max(fe(i,:)))) = true; end
if ~strcmp(c.kb_per_mm, 'filipov2017'), error('only kb_per_mm = "filipov2017" is read here'); end
ks = keys(edges);
Hinge = []; Kf = []; HA = []; Bd = []; BA = [];
for i = 1:numel(ks)
  e = edges(ks{i});
  if numel(e.wings) == 2
    L0 = norm(Node(e.w,:)-Node(e.u,:));
    if isKey(folds, ks{i}), k = c.kf_per_mm; else k = c.C_B*D*(L0/t)^(1/3)/L0; end
    Hinge(end+1,:) = [e.u, e.w, e.wings(1), e.wings(2)]; Kf(end+1,1) = k; HA(end+1,1) = e.A;
  else
    Bd(end+1,:) = [e.u, e.w]; BA(end+1,1) = e.A;
  end
end
% MERLIN2 takes the hinges' bars first: a spring's length is its bar's.
Bars = [Hinge(:,1:2); Bd];
Dv = Node(Bars(:,1),:) - Node(Bars(:,2),:); L = sqrt(sum(Dv.^2,2)); Dv = Dv./L;
nb = size(Bars,1); Nn = size(Node,1);
B = sparse(repmat((1:nb)',1,6), [3*Bars(:,1)-2, 3*Bars(:,1)-1, 3*Bars(:,1), 3*Bars(:,2)-2, 3*Bars(:,2)-1, 3*Bars(:,2)], [Dv, -Dv], nb, 3*Nn);
truss.Node = Node; truss.Bars = Bars; truss.B = B; truss.L = L; truss.A = [HA; BA];
truss.CM = @(Ex) deal(E*Ex, E*ones(size(Ex)));
Sp = c.supports; rs = [];
for i = 1:size(Sp,1), n = Sp(i,1)+1; for d = 1:3, if Sp(i,d+1), rs(end+1) = 3*(n-1)+d; end, end, end
truss.FixedDofs = unique(rs);
angles.bend = zeros(0,4); angles.fold = Hinge; angles.Kf = Kf; angles.Kb = []; angles.pb0 = [];
pf0 = zeros(size(Hinge,1),1); for i = 1:size(Hinge,1), pf0(i) = FoldKe(Node,Hinge(i,:)); end
angles.pf0 = pf0;
wrap = @(x) mod(x+pi, 2*pi)-pi;
angles.CMfold = @(he,h0,kf,L0) deal(L0.*kf.*wrap(he-h0), L0.*kf);
angles.CMbend = angles.CMfold;
F = zeros(3*Nn,1); Ld = c.loads;
for i = 1:size(Ld,1), n = Ld(i,1)+1; F(3*n-2:3*n) = F(3*n-2:3*n) + Ld(i,2:4)'; end
W = -sum(F); meas = c.deflection_nodes + 1;
free = setdiff(1:3*Nn, truss.FixedDofs);
[~,K0] = GlobalK_fast_ver(zeros(3*Nn,1),Node,truss,angles);
u = zeros(3*Nn,1); u(free) = K0(free,free)\F(free);
fprintf('%s: %d bars, %d hinges, load %.4f N\n', casefile, nb, size(Hinge,1), W);
fprintf('linear_deflection_mm %.6f\n', -mean(u(3*meas)));
K0r = K0 - speye(3*Nn)*1e-5; u(free) = K0r(free,free)\F(free);
fprintf('  (without MERLIN2''s 1e-5 on the diagonal: %.6f)\n', -mean(u(3*meas)));
opt.LoadType = 'Force'; opt.Load = F; opt.InitialLoadFactor = b; opt.MaxIcr = maxicr;
% MERLIN2 passes (Node, U, icrm); a PathAnalysis that also passes lambda stops past the load.
opt.StopCriterion = @(varargin) numel(varargin) >= 4 && varargin{4} > 1.02;
tic; [Uhis,Fhis] = PathAnalysis(truss,angles,opt); seconds = toc;
defl = @(U) -mean(U(3*meas));
[peak, ip] = max(Fhis);
i1 = find(Fhis >= 1, 1);
% A limit point before the load (the load factor falls) is a collapse.
if ~isempty(i1) && all(diff([0; Fhis(1:i1)]) > 0)
  if i1 == 1, U0 = zeros(3*Nn,1); l0 = 0; else U0 = Uhis(:,i1-1); l0 = Fhis(i1-1); end
  U = U0 + (1-l0)/(Fhis(i1)-l0)*(Uhis(:,i1)-U0);
  for it = 1:50
    [IF,K] = GlobalK_fast_ver(U,Node,truss,angles);
    du = zeros(3*Nn,1); du(free) = K(free,free)\(F(free)-IF(free)); U = U+du;
    if norm(du) < 1e-10, break; end
  end
  fprintf('deflection_mm %.6f\ncollapse_load_n none\n', defl(U));
else
  fprintf('deflection_mm none\ncollapse_load_n %.6f (increment %d of %d, lambda %.6f)\n', peak*W, ip, numel(Fhis), peak);
end
fprintf('%d increments in %.1f s\n', numel(Fhis), seconds);
end
